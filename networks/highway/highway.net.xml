<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T15:29:26.923681+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="highway.nod.xml"/>
        <edge-files value="highway.edg.xml"/>
    </input>

    <output>
        <write-license value="false"/>
        <output-file value="highway.net.xml.bco6kfdn.tmp"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.radius value="8"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="false"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="8"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="8" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-220.00,2700.00,1520.00" origBoundary="0.00,-220.00,2700.00,1520.00" projParameter="!"/>

    <edge id=":eb_a.100_0" function="internal">
        <lane id=":eb_a.100_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="100.00,-14.25 100.00,-14.25"/>
        <lane id=":eb_a.100_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="100.00,-10.75 100.00,-10.75"/>
        <lane id=":eb_a.100_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="100.00,-7.25 100.00,-7.25"/>
        <lane id=":eb_a.100_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="100.00,-3.75 100.00,-3.75"/>
    </edge>
    <edge id=":eb_a.150_0" function="internal">
        <lane id=":eb_a.150_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="150.00,-14.25 150.00,-14.25"/>
        <lane id=":eb_a.150_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="150.00,-10.75 150.00,-10.75"/>
        <lane id=":eb_a.150_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="150.00,-7.25 150.00,-7.25"/>
        <lane id=":eb_a.150_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="150.00,-3.75 150.00,-3.75"/>
    </edge>
    <edge id=":eb_a.200_0" function="internal">
        <lane id=":eb_a.200_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="200.00,-14.25 200.00,-14.25"/>
        <lane id=":eb_a.200_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="200.00,-10.75 200.00,-10.75"/>
        <lane id=":eb_a.200_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="200.00,-7.25 200.00,-7.25"/>
        <lane id=":eb_a.200_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="200.00,-3.75 200.00,-3.75"/>
    </edge>
    <edge id=":eb_a.50_0" function="internal">
        <lane id=":eb_a.50_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="50.00,-14.25 50.00,-14.25"/>
        <lane id=":eb_a.50_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="50.00,-10.75 50.00,-10.75"/>
        <lane id=":eb_a.50_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="50.00,-7.25 50.00,-7.25"/>
        <lane id=":eb_a.50_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="50.00,-3.75 50.00,-3.75"/>
    </edge>
    <edge id=":eb_b.100_0" function="internal">
        <lane id=":eb_b.100_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="350.00,-14.25 350.00,-14.25"/>
        <lane id=":eb_b.100_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="350.00,-10.75 350.00,-10.75"/>
        <lane id=":eb_b.100_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="350.00,-7.25 350.00,-7.25"/>
        <lane id=":eb_b.100_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="350.00,-3.75 350.00,-3.75"/>
    </edge>
    <edge id=":eb_b.150_0" function="internal">
        <lane id=":eb_b.150_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="400.00,-14.25 400.00,-14.25"/>
        <lane id=":eb_b.150_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="400.00,-10.75 400.00,-10.75"/>
        <lane id=":eb_b.150_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="400.00,-7.25 400.00,-7.25"/>
        <lane id=":eb_b.150_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="400.00,-3.75 400.00,-3.75"/>
    </edge>
    <edge id=":eb_b.200_0" function="internal">
        <lane id=":eb_b.200_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="450.00,-14.25 450.00,-14.25"/>
        <lane id=":eb_b.200_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="450.00,-10.75 450.00,-10.75"/>
        <lane id=":eb_b.200_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="450.00,-7.25 450.00,-7.25"/>
        <lane id=":eb_b.200_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="450.00,-3.75 450.00,-3.75"/>
    </edge>
    <edge id=":eb_b.250_0" function="internal">
        <lane id=":eb_b.250_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="500.00,-14.25 500.00,-14.25"/>
        <lane id=":eb_b.250_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="500.00,-10.75 500.00,-10.75"/>
        <lane id=":eb_b.250_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="500.00,-7.25 500.00,-7.25"/>
        <lane id=":eb_b.250_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="500.00,-3.75 500.00,-3.75"/>
    </edge>
    <edge id=":eb_b.300_0" function="internal">
        <lane id=":eb_b.300_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="550.00,-14.25 550.00,-14.25"/>
        <lane id=":eb_b.300_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="550.00,-10.75 550.00,-10.75"/>
        <lane id=":eb_b.300_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="550.00,-7.25 550.00,-7.25"/>
        <lane id=":eb_b.300_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="550.00,-3.75 550.00,-3.75"/>
    </edge>
    <edge id=":eb_b.350_0" function="internal">
        <lane id=":eb_b.350_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="600.00,-14.25 600.00,-14.25"/>
        <lane id=":eb_b.350_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="600.00,-10.75 600.00,-10.75"/>
        <lane id=":eb_b.350_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="600.00,-7.25 600.00,-7.25"/>
        <lane id=":eb_b.350_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="600.00,-3.75 600.00,-3.75"/>
    </edge>
    <edge id=":eb_b.400_0" function="internal">
        <lane id=":eb_b.400_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="650.00,-14.25 650.00,-14.25"/>
        <lane id=":eb_b.400_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="650.00,-10.75 650.00,-10.75"/>
        <lane id=":eb_b.400_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="650.00,-7.25 650.00,-7.25"/>
        <lane id=":eb_b.400_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="650.00,-3.75 650.00,-3.75"/>
    </edge>
    <edge id=":eb_b.50_0" function="internal">
        <lane id=":eb_b.50_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="300.00,-14.25 300.00,-14.25"/>
        <lane id=":eb_b.50_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="300.00,-10.75 300.00,-10.75"/>
        <lane id=":eb_b.50_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="300.00,-7.25 300.00,-7.25"/>
        <lane id=":eb_b.50_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="300.00,-3.75 300.00,-3.75"/>
    </edge>
    <edge id=":eb_c.1037_0" function="internal">
        <lane id=":eb_c.1037_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,566.09 1364.25,566.09"/>
        <lane id=":eb_c.1037_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,566.09 1360.75,566.09"/>
        <lane id=":eb_c.1037_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,566.09 1357.25,566.09"/>
        <lane id=":eb_c.1037_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,566.09 1353.75,566.09"/>
    </edge>
    <edge id=":eb_c.1086_0" function="internal">
        <lane id=":eb_c.1086_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,615.48 1364.25,615.48"/>
        <lane id=":eb_c.1086_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,615.48 1360.75,615.48"/>
        <lane id=":eb_c.1086_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,615.48 1357.25,615.48"/>
        <lane id=":eb_c.1086_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,615.48 1353.75,615.48"/>
    </edge>
    <edge id=":eb_c.1136_0" function="internal">
        <lane id=":eb_c.1136_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,664.86 1364.25,664.86"/>
        <lane id=":eb_c.1136_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,664.86 1360.75,664.86"/>
        <lane id=":eb_c.1136_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,664.86 1357.25,664.86"/>
        <lane id=":eb_c.1136_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,664.86 1353.75,664.86"/>
    </edge>
    <edge id=":eb_c.1185_0" function="internal">
        <lane id=":eb_c.1185_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,714.24 1364.25,714.24"/>
        <lane id=":eb_c.1185_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,714.24 1360.75,714.24"/>
        <lane id=":eb_c.1185_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,714.24 1357.25,714.24"/>
        <lane id=":eb_c.1185_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,714.24 1353.75,714.24"/>
    </edge>
    <edge id=":eb_c.1235_0" function="internal">
        <lane id=":eb_c.1235_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,763.63 1364.25,763.63"/>
        <lane id=":eb_c.1235_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,763.63 1360.75,763.63"/>
        <lane id=":eb_c.1235_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,763.63 1357.25,763.63"/>
        <lane id=":eb_c.1235_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,763.63 1353.75,763.63"/>
    </edge>
    <edge id=":eb_c.1284_0" function="internal">
        <lane id=":eb_c.1284_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,813.02 1364.25,813.02"/>
        <lane id=":eb_c.1284_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,813.02 1360.75,813.02"/>
        <lane id=":eb_c.1284_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,813.02 1357.25,813.02"/>
        <lane id=":eb_c.1284_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,813.02 1353.75,813.02"/>
    </edge>
    <edge id=":eb_c.1333_0" function="internal">
        <lane id=":eb_c.1333_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1364.42,862.12 1364.43,862.39"/>
        <lane id=":eb_c.1333_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1360.93,862.21 1360.93,862.50"/>
        <lane id=":eb_c.1333_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1357.43,862.29 1357.44,862.60"/>
        <lane id=":eb_c.1333_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1353.93,862.38 1353.94,862.71"/>
    </edge>
    <edge id=":eb_c.1383_0" function="internal">
        <lane id=":eb_c.1383_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1368.50,910.72 1368.54,910.97"/>
        <lane id=":eb_c.1383_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1365.03,911.19 1365.07,911.48"/>
        <lane id=":eb_c.1383_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1361.57,911.67 1361.61,911.98"/>
        <lane id=":eb_c.1383_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1358.10,912.15 1358.15,912.48"/>
    </edge>
    <edge id=":eb_c.1432_0" function="internal">
        <lane id=":eb_c.1432_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1377.99,958.57 1378.06,958.83"/>
        <lane id=":eb_c.1432_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1374.60,959.43 1374.67,959.71"/>
        <lane id=":eb_c.1432_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1371.21,960.28 1371.28,960.58"/>
        <lane id=":eb_c.1432_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1367.81,961.14 1367.89,961.46"/>
    </edge>
    <edge id=":eb_c.148_0" function="internal">
        <lane id=":eb_c.148_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="848.16,-14.25 848.16,-14.25"/>
        <lane id=":eb_c.148_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="848.16,-10.75 848.16,-10.75"/>
        <lane id=":eb_c.148_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="848.16,-7.25 848.16,-7.25"/>
        <lane id=":eb_c.148_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="848.16,-3.75 848.16,-3.75"/>
    </edge>
    <edge id=":eb_c.1482_0" function="internal">
        <lane id=":eb_c.1482_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1392.78,1005.05 1392.86,1005.28"/>
        <lane id=":eb_c.1482_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1389.50,1006.28 1389.60,1006.54"/>
        <lane id=":eb_c.1482_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1386.22,1007.50 1386.33,1007.80"/>
        <lane id=":eb_c.1482_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1382.94,1008.73 1383.06,1009.05"/>
    </edge>
    <edge id=":eb_c.1531_0" function="internal">
        <lane id=":eb_c.1531_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1412.64,1049.57 1412.77,1049.82"/>
        <lane id=":eb_c.1531_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1409.53,1051.17 1409.66,1051.43"/>
        <lane id=":eb_c.1531_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1406.41,1052.77 1406.55,1053.04"/>
        <lane id=":eb_c.1531_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1403.30,1054.36 1403.44,1054.64"/>
    </edge>
    <edge id=":eb_c.1580_0" function="internal">
        <lane id=":eb_c.1580_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1437.37,1091.62 1437.52,1091.84"/>
        <lane id=":eb_c.1580_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1434.46,1093.55 1434.62,1093.79"/>
        <lane id=":eb_c.1580_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1431.54,1095.48 1431.71,1095.74"/>
        <lane id=":eb_c.1580_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1428.62,1097.42 1428.80,1097.69"/>
    </edge>
    <edge id=":eb_c.1630_0" function="internal">
        <lane id=":eb_c.1630_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1466.64,1130.63 1466.81,1130.83"/>
        <lane id=":eb_c.1630_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1463.96,1132.87 1464.14,1133.09"/>
        <lane id=":eb_c.1630_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1461.27,1135.12 1461.47,1135.36"/>
        <lane id=":eb_c.1630_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1458.59,1137.37 1458.80,1137.62"/>
    </edge>
    <edge id=":eb_c.1679_0" function="internal">
        <lane id=":eb_c.1679_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1500.09,1166.13 1500.26,1166.28"/>
        <lane id=":eb_c.1679_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1497.67,1168.65 1497.87,1168.84"/>
        <lane id=":eb_c.1679_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1495.25,1171.18 1495.48,1171.40"/>
        <lane id=":eb_c.1679_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1492.83,1173.71 1493.09,1173.96"/>
    </edge>
    <edge id=":eb_c.1728_0" function="internal">
        <lane id=":eb_c.1728_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1537.29,1197.64 1537.52,1197.82"/>
        <lane id=":eb_c.1728_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1535.18,1200.43 1535.41,1200.61"/>
        <lane id=":eb_c.1728_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1533.06,1203.22 1533.31,1203.41"/>
        <lane id=":eb_c.1728_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1530.95,1206.02 1531.20,1206.20"/>
    </edge>
    <edge id=":eb_c.1778_0" function="internal">
        <lane id=":eb_c.1778_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1577.80,1224.84 1578.02,1224.97"/>
        <lane id=":eb_c.1778_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1576.00,1227.84 1576.25,1227.99"/>
        <lane id=":eb_c.1778_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1574.20,1230.84 1574.47,1231.00"/>
        <lane id=":eb_c.1778_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1572.40,1233.85 1572.69,1234.02"/>
    </edge>
    <edge id=":eb_c.1827_0" function="internal">
        <lane id=":eb_c.1827_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1621.07,1247.32 1621.32,1247.43"/>
        <lane id=":eb_c.1827_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1619.62,1250.50 1619.89,1250.62"/>
        <lane id=":eb_c.1827_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1618.18,1253.69 1618.46,1253.82"/>
        <lane id=":eb_c.1827_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1616.74,1256.88 1617.03,1257.01"/>
    </edge>
    <edge id=":eb_c.1877_0" function="internal">
        <lane id=":eb_c.1877_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1666.60,1264.82 1666.82,1264.90"/>
        <lane id=":eb_c.1877_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1665.51,1268.15 1665.77,1268.23"/>
        <lane id=":eb_c.1877_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1664.43,1271.48 1664.73,1271.57"/>
        <lane id=":eb_c.1877_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1663.34,1274.81 1663.68,1274.91"/>
    </edge>
    <edge id=":eb_c.1926_0" function="internal">
        <lane id=":eb_c.1926_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1713.80,1277.14 1714.04,1277.19"/>
        <lane id=":eb_c.1926_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1713.09,1280.57 1713.36,1280.62"/>
        <lane id=":eb_c.1926_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1712.38,1283.99 1712.69,1284.06"/>
        <lane id=":eb_c.1926_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1711.67,1287.42 1712.01,1287.49"/>
    </edge>
    <edge id=":eb_c.1975_0" function="internal">
        <lane id=":eb_c.1975_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1762.06,1284.10 1762.30,1284.12"/>
        <lane id=":eb_c.1975_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1761.74,1287.58 1762.02,1287.61"/>
        <lane id=":eb_c.1975_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1761.42,1291.07 1761.74,1291.10"/>
        <lane id=":eb_c.1975_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1761.11,1294.56 1761.45,1294.58"/>
    </edge>
    <edge id=":eb_c.198_0" function="internal">
        <lane id=":eb_c.198_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="897.39,-14.25 897.71,-14.25"/>
        <lane id=":eb_c.198_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="897.39,-10.75 897.70,-10.75"/>
        <lane id=":eb_c.198_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="897.39,-7.25 897.68,-7.25"/>
        <lane id=":eb_c.198_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="897.39,-3.75 897.67,-3.75"/>
    </edge>
    <edge id=":eb_c.2025_0" function="internal">
        <lane id=":eb_c.2025_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1811.07,1285.75 1811.07,1285.75"/>
        <lane id=":eb_c.2025_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1811.07,1289.25 1811.07,1289.25"/>
        <lane id=":eb_c.2025_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1811.07,1292.75 1811.07,1292.75"/>
        <lane id=":eb_c.2025_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1811.07,1296.25 1811.07,1296.25"/>
    </edge>
    <edge id=":eb_c.2074_0" function="internal">
        <lane id=":eb_c.2074_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1860.46,1285.75 1860.46,1285.75"/>
        <lane id=":eb_c.2074_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1860.46,1289.25 1860.46,1289.25"/>
        <lane id=":eb_c.2074_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1860.46,1292.75 1860.46,1292.75"/>
        <lane id=":eb_c.2074_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1860.46,1296.25 1860.46,1296.25"/>
    </edge>
    <edge id=":eb_c.2124_0" function="internal">
        <lane id=":eb_c.2124_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1909.84,1285.75 1909.84,1285.75"/>
        <lane id=":eb_c.2124_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1909.84,1289.25 1909.84,1289.25"/>
        <lane id=":eb_c.2124_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1909.84,1292.75 1909.84,1292.75"/>
        <lane id=":eb_c.2124_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1909.84,1296.25 1909.84,1296.25"/>
    </edge>
    <edge id=":eb_c.2173_0" function="internal">
        <lane id=":eb_c.2173_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1959.22,1285.75 1959.22,1285.75"/>
        <lane id=":eb_c.2173_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1959.22,1289.25 1959.22,1289.25"/>
        <lane id=":eb_c.2173_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1959.22,1292.75 1959.22,1292.75"/>
        <lane id=":eb_c.2173_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1959.22,1296.25 1959.22,1296.25"/>
    </edge>
    <edge id=":eb_c.2222_0" function="internal">
        <lane id=":eb_c.2222_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2008.61,1285.75 2008.61,1285.75"/>
        <lane id=":eb_c.2222_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2008.61,1289.25 2008.61,1289.25"/>
        <lane id=":eb_c.2222_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2008.61,1292.75 2008.61,1292.75"/>
        <lane id=":eb_c.2222_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2008.61,1296.25 2008.61,1296.25"/>
    </edge>
    <edge id=":eb_c.2272_0" function="internal">
        <lane id=":eb_c.2272_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2058.00,1285.75 2058.00,1285.75"/>
        <lane id=":eb_c.2272_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2058.00,1289.25 2058.00,1289.25"/>
        <lane id=":eb_c.2272_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2058.00,1292.75 2058.00,1292.75"/>
        <lane id=":eb_c.2272_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2058.00,1296.25 2058.00,1296.25"/>
    </edge>
    <edge id=":eb_c.2321_0" function="internal">
        <lane id=":eb_c.2321_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2107.38,1285.75 2107.38,1285.75"/>
        <lane id=":eb_c.2321_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2107.38,1289.25 2107.38,1289.25"/>
        <lane id=":eb_c.2321_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2107.38,1292.75 2107.38,1292.75"/>
        <lane id=":eb_c.2321_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2107.38,1296.25 2107.38,1296.25"/>
    </edge>
    <edge id=":eb_c.2370_0" function="internal">
        <lane id=":eb_c.2370_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2156.76,1285.75 2156.76,1285.75"/>
        <lane id=":eb_c.2370_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2156.76,1289.25 2156.76,1289.25"/>
        <lane id=":eb_c.2370_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2156.76,1292.75 2156.76,1292.75"/>
        <lane id=":eb_c.2370_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2156.76,1296.25 2156.76,1296.25"/>
    </edge>
    <edge id=":eb_c.2420_0" function="internal">
        <lane id=":eb_c.2420_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2206.15,1285.75 2206.15,1285.75"/>
        <lane id=":eb_c.2420_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2206.15,1289.25 2206.15,1289.25"/>
        <lane id=":eb_c.2420_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2206.15,1292.75 2206.15,1292.75"/>
        <lane id=":eb_c.2420_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2206.15,1296.25 2206.15,1296.25"/>
    </edge>
    <edge id=":eb_c.2469_0" function="internal">
        <lane id=":eb_c.2469_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2255.54,1285.75 2255.54,1285.75"/>
        <lane id=":eb_c.2469_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2255.54,1289.25 2255.54,1289.25"/>
        <lane id=":eb_c.2469_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2255.54,1292.75 2255.54,1292.75"/>
        <lane id=":eb_c.2469_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2255.54,1296.25 2255.54,1296.25"/>
    </edge>
    <edge id=":eb_c.247_0" function="internal">
        <lane id=":eb_c.247_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="947.19,-11.84 947.55,-11.80"/>
        <lane id=":eb_c.247_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="946.86,-8.36 947.17,-8.32"/>
        <lane id=":eb_c.247_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="946.53,-4.87 946.80,-4.84"/>
        <lane id=":eb_c.247_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="946.19,-1.39 946.42,-1.36"/>
    </edge>
    <edge id=":eb_c.2519_0" function="internal">
        <lane id=":eb_c.2519_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2304.92,1285.75 2304.92,1285.75"/>
        <lane id=":eb_c.2519_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2304.92,1289.25 2304.92,1289.25"/>
        <lane id=":eb_c.2519_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2304.92,1292.75 2304.92,1292.75"/>
        <lane id=":eb_c.2519_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2304.92,1296.25 2304.92,1296.25"/>
    </edge>
    <edge id=":eb_c.2568_0" function="internal">
        <lane id=":eb_c.2568_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2354.30,1285.75 2354.30,1285.75"/>
        <lane id=":eb_c.2568_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2354.30,1289.25 2354.30,1289.25"/>
        <lane id=":eb_c.2568_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2354.30,1292.75 2354.30,1292.75"/>
        <lane id=":eb_c.2568_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2354.30,1296.25 2354.30,1296.25"/>
    </edge>
    <edge id=":eb_c.2617_0" function="internal">
        <lane id=":eb_c.2617_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2403.69,1285.75 2403.69,1285.75"/>
        <lane id=":eb_c.2617_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2403.69,1289.25 2403.69,1289.25"/>
        <lane id=":eb_c.2617_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2403.69,1292.75 2403.69,1292.75"/>
        <lane id=":eb_c.2617_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2403.69,1296.25 2403.69,1296.25"/>
    </edge>
    <edge id=":eb_c.2667_0" function="internal">
        <lane id=":eb_c.2667_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2453.07,1285.75 2453.07,1285.75"/>
        <lane id=":eb_c.2667_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2453.07,1289.25 2453.07,1289.25"/>
        <lane id=":eb_c.2667_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2453.07,1292.75 2453.07,1292.75"/>
        <lane id=":eb_c.2667_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2453.07,1296.25 2453.07,1296.25"/>
    </edge>
    <edge id=":eb_c.2716_0" function="internal">
        <lane id=":eb_c.2716_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2502.46,1285.75 2502.46,1285.75"/>
        <lane id=":eb_c.2716_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2502.46,1289.25 2502.46,1289.25"/>
        <lane id=":eb_c.2716_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2502.46,1292.75 2502.46,1292.75"/>
        <lane id=":eb_c.2716_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2502.46,1296.25 2502.46,1296.25"/>
    </edge>
    <edge id=":eb_c.2766_0" function="internal">
        <lane id=":eb_c.2766_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2551.84,1285.75 2551.84,1285.75"/>
        <lane id=":eb_c.2766_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2551.84,1289.25 2551.84,1289.25"/>
        <lane id=":eb_c.2766_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2551.84,1292.75 2551.84,1292.75"/>
        <lane id=":eb_c.2766_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2551.84,1296.25 2551.84,1296.25"/>
    </edge>
    <edge id=":eb_c.2815_0" function="internal">
        <lane id=":eb_c.2815_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2601.23,1285.75 2601.23,1285.75"/>
        <lane id=":eb_c.2815_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2601.23,1289.25 2601.23,1289.25"/>
        <lane id=":eb_c.2815_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2601.23,1292.75 2601.23,1292.75"/>
        <lane id=":eb_c.2815_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2601.23,1296.25 2601.23,1296.25"/>
    </edge>
    <edge id=":eb_c.2864_0" function="internal">
        <lane id=":eb_c.2864_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.62,1285.75 2650.62,1285.75"/>
        <lane id=":eb_c.2864_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.62,1289.25 2650.62,1289.25"/>
        <lane id=":eb_c.2864_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.62,1292.75 2650.62,1292.75"/>
        <lane id=":eb_c.2864_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.62,1296.25 2650.62,1296.25"/>
    </edge>
    <edge id=":eb_c.296_0" function="internal">
        <lane id=":eb_c.296_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="996.54,-4.10 996.87,-4.03"/>
        <lane id=":eb_c.296_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="995.82,-0.67 996.12,-0.61"/>
        <lane id=":eb_c.296_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="995.09,2.75 995.37,2.81"/>
        <lane id=":eb_c.296_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="994.37,6.18 994.62,6.23"/>
    </edge>
    <edge id=":eb_c.346_0" function="internal">
        <lane id=":eb_c.346_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1044.75,8.89 1045.06,8.99"/>
        <lane id=":eb_c.346_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1043.66,12.22 1043.95,12.32"/>
        <lane id=":eb_c.346_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1042.57,15.55 1042.85,15.64"/>
        <lane id=":eb_c.346_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1041.49,18.87 1041.75,18.96"/>
    </edge>
    <edge id=":eb_c.395_0" function="internal">
        <lane id=":eb_c.395_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1091.26,26.98 1091.56,27.12"/>
        <lane id=":eb_c.395_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1089.84,30.18 1090.12,30.31"/>
        <lane id=":eb_c.395_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1088.41,33.38 1088.68,33.50"/>
        <lane id=":eb_c.395_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1086.99,36.57 1087.24,36.69"/>
    </edge>
    <edge id=":eb_c.444_0" function="internal">
        <lane id=":eb_c.444_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1135.58,49.97 1135.89,50.15"/>
        <lane id=":eb_c.444_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1133.82,52.99 1134.09,53.15"/>
        <lane id=":eb_c.444_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1132.06,56.02 1132.30,56.16"/>
        <lane id=":eb_c.444_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1130.31,59.05 1130.50,59.16"/>
    </edge>
    <edge id=":eb_c.49_0" function="internal">
        <lane id=":eb_c.49_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="749.38,-14.25 749.38,-14.25"/>
        <lane id=":eb_c.49_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="749.38,-10.75 749.38,-10.75"/>
        <lane id=":eb_c.49_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="749.38,-7.25 749.38,-7.25"/>
        <lane id=":eb_c.49_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="749.38,-3.75 749.38,-3.75"/>
    </edge>
    <edge id=":eb_c.494_0" function="internal">
        <lane id=":eb_c.494_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1177.20,77.59 1177.46,77.79"/>
        <lane id=":eb_c.494_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1175.11,80.40 1175.35,80.58"/>
        <lane id=":eb_c.494_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1173.01,83.20 1173.25,83.38"/>
        <lane id=":eb_c.494_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1170.92,86.01 1171.14,86.17"/>
    </edge>
    <edge id=":eb_c.543_0" function="internal">
        <lane id=":eb_c.543_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1215.58,109.50 1215.83,109.73"/>
        <lane id=":eb_c.543_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1213.21,112.07 1213.43,112.28"/>
        <lane id=":eb_c.543_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1210.84,114.65 1211.04,114.84"/>
        <lane id=":eb_c.543_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1208.46,117.22 1208.65,117.39"/>
    </edge>
    <edge id=":eb_c.593_0" function="internal">
        <lane id=":eb_c.593_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1250.30,145.35 1250.52,145.60"/>
        <lane id=":eb_c.593_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1247.68,147.66 1247.88,147.90"/>
        <lane id=":eb_c.593_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1245.05,149.97 1245.24,150.19"/>
        <lane id=":eb_c.593_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1242.42,152.29 1242.59,152.48"/>
    </edge>
    <edge id=":eb_c.642_0" function="internal">
        <lane id=":eb_c.642_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1280.99,184.72 1281.20,185.02"/>
        <lane id=":eb_c.642_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1278.14,186.74 1278.32,187.00"/>
        <lane id=":eb_c.642_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1275.28,188.76 1275.43,188.98"/>
        <lane id=":eb_c.642_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1272.42,190.78 1272.54,190.95"/>
    </edge>
    <edge id=":eb_c.691_0" function="internal">
        <lane id=":eb_c.691_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1307.29,227.19 1307.45,227.49"/>
        <lane id=":eb_c.691_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1304.22,228.88 1304.37,229.15"/>
        <lane id=":eb_c.691_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1301.15,230.56 1301.29,230.81"/>
        <lane id=":eb_c.691_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1298.09,232.24 1298.21,232.47"/>
    </edge>
    <edge id=":eb_c.741_0" function="internal">
        <lane id=":eb_c.741_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1328.86,272.22 1328.98,272.52"/>
        <lane id=":eb_c.741_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1325.63,273.57 1325.75,273.85"/>
        <lane id=":eb_c.741_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1322.40,274.92 1322.51,275.18"/>
        <lane id=":eb_c.741_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1319.17,276.27 1319.27,276.51"/>
    </edge>
    <edge id=":eb_c.790_0" function="internal">
        <lane id=":eb_c.790_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1345.47,319.28 1345.56,319.61"/>
        <lane id=":eb_c.790_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1342.11,320.29 1342.20,320.59"/>
        <lane id=":eb_c.790_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1338.76,321.29 1338.84,321.56"/>
        <lane id=":eb_c.790_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1335.41,322.30 1335.48,322.53"/>
    </edge>
    <edge id=":eb_c.840_0" function="internal">
        <lane id=":eb_c.840_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1356.92,367.88 1356.99,368.23"/>
        <lane id=":eb_c.840_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1353.48,368.52 1353.54,368.83"/>
        <lane id=":eb_c.840_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1350.04,369.16 1350.09,369.42"/>
        <lane id=":eb_c.840_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1346.60,369.79 1346.64,370.02"/>
    </edge>
    <edge id=":eb_c.889_0" function="internal">
        <lane id=":eb_c.889_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1363.11,417.44 1363.13,417.77"/>
        <lane id=":eb_c.889_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1359.62,417.69 1359.64,418.00"/>
        <lane id=":eb_c.889_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1356.12,417.93 1356.14,418.22"/>
        <lane id=":eb_c.889_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1352.63,418.18 1352.65,418.45"/>
    </edge>
    <edge id=":eb_c.938_0" function="internal">
        <lane id=":eb_c.938_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,467.32 1364.25,467.32"/>
        <lane id=":eb_c.938_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,467.32 1360.75,467.32"/>
        <lane id=":eb_c.938_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,467.32 1357.25,467.32"/>
        <lane id=":eb_c.938_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,467.32 1353.75,467.32"/>
    </edge>
    <edge id=":eb_c.988_0" function="internal">
        <lane id=":eb_c.988_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1364.25,516.70 1364.25,516.70"/>
        <lane id=":eb_c.988_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1360.75,516.70 1360.75,516.70"/>
        <lane id=":eb_c.988_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1357.25,516.70 1357.25,516.70"/>
        <lane id=":eb_c.988_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1353.75,516.70 1353.75,516.70"/>
    </edge>
    <edge id=":eb_c.99_0" function="internal">
        <lane id=":eb_c.99_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="798.77,-14.25 798.77,-14.25"/>
        <lane id=":eb_c.99_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="798.77,-10.75 798.77,-10.75"/>
        <lane id=":eb_c.99_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="798.77,-7.25 798.77,-7.25"/>
        <lane id=":eb_c.99_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="798.77,-3.75 798.77,-3.75"/>
    </edge>
    <edge id=":eb_entry.130_0" function="internal">
        <lane id=":eb_entry.130_0_0" index="0" allow="passenger" speed="16.67" length="2.05" width="3.50" shape="658.16,-19.34 656.26,-20.12"/>
    </edge>
    <edge id=":eb_entry.43_0" function="internal">
        <lane id=":eb_entry.43_0_0" index="0" allow="passenger" speed="16.67" length="0.22" width="3.50" shape="581.64,-59.75 581.84,-59.66"/>
    </edge>
    <edge id=":eb_entry.87_0" function="internal">
        <lane id=":eb_entry.87_0_0" index="0" allow="passenger" speed="16.67" length="0.10" width="3.50" shape="620.00,-39.50 620.00,-39.50"/>
    </edge>
    <edge id=":eb_exit.137_0" function="internal">
        <lane id=":eb_exit.137_0_0" index="0" allow="passenger" speed="16.67" length="0.23" width="3.50" shape="375.73,-59.73 375.95,-59.82"/>
    </edge>
    <edge id=":eb_exit.46_0" function="internal">
        <lane id=":eb_exit.46_0_0" index="0" allow="passenger" speed="16.67" length="2.04" width="3.50" shape="296.08,-20.20 294.27,-19.27"/>
    </edge>
    <edge id=":eb_exit.91_0" function="internal">
        <lane id=":eb_exit.91_0_0" index="0" allow="passenger" speed="16.67" length="0.10" width="3.50" shape="335.00,-39.50 335.00,-39.50"/>
    </edge>
    <edge id=":eb_off_0" function="internal">
        <lane id=":eb_off_0_0" index="0" allow="passenger" speed="22.23" length="24.45" width="3.50" shape="272.33,-14.25 280.46,-14.98 286.86,-16.69 291.89,-18.65 295.89,-20.14"/>
    </edge>
    <edge id=":eb_off_1" function="internal">
        <lane id=":eb_off_1_0" index="0" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="272.33,-14.25 298.74,-14.25"/>
        <lane id=":eb_off_1_1" index="1" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="272.33,-10.75 298.74,-10.75"/>
        <lane id=":eb_off_1_2" index="2" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="272.33,-7.25 298.74,-7.25"/>
        <lane id=":eb_off_1_3" index="3" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="272.33,-3.75 298.74,-3.75"/>
    </edge>
    <edge id=":eb_on_0" function="internal">
        <lane id=":eb_on_0_0" index="0" allow="passenger" speed="22.23" length="24.60" width="3.50" shape="656.45,-20.04 660.32,-18.33 665.24,-16.43 671.52,-14.89 679.48,-14.25"/>
        <lane id=":eb_on_0_1" index="1" allow="passenger" speed="22.23" length="24.60" width="3.50" shape="656.45,-20.04 660.25,-17.78 665.04,-14.68 671.29,-11.93 679.48,-10.75"/>
    </edge>
    <edge id=":eb_on_2" function="internal">
        <lane id=":eb_on_2_0" index="0" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="653.62,-14.25 679.48,-14.25"/>
        <lane id=":eb_on_2_1" index="1" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="653.62,-10.75 679.48,-10.75"/>
        <lane id=":eb_on_2_2" index="2" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="653.62,-7.25 679.48,-7.25"/>
        <lane id=":eb_on_2_3" index="3" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="653.62,-3.75 679.48,-3.75"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="2328.25,1381.50 2327.64,1377.23 2325.81,1374.19 2322.77,1372.36 2318.50,1371.75"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="passenger" speed="9.27" length="17.39" width="3.50" shape="2341.38,1369.14 2337.17,1370.38 2334.16,1372.86 2332.35,1376.56 2331.75,1381.50"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="passenger" speed="15.28" length="23.04" width="3.50" shape="2341.38,1369.14 2336.42,1369.82 2329.96,1370.69 2323.49,1371.43 2318.50,1371.75"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="passenger" speed="9.73" length="4.23" width="3.50" shape="2318.50,1368.25 2322.68,1368.85"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="passenger" speed="9.73" length="17.14" width="3.50" shape="2322.68,1368.85 2324.30,1369.08 2328.44,1371.56 2330.92,1375.70 2331.75,1381.50"/>
    </edge>
    <edge id=":n12.40_0" function="internal">
        <lane id=":n12.40_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2290.00,1371.75 2290.00,1371.75"/>
    </edge>
    <edge id=":n12.40_1" function="internal">
        <lane id=":n12.40_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2290.00,1368.25 2290.00,1368.25"/>
    </edge>
    <edge id=":n12.80_0" function="internal">
        <lane id=":n12.80_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2250.00,1371.75 2250.00,1371.75"/>
    </edge>
    <edge id=":n12.80_1" function="internal">
        <lane id=":n12.80_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2250.00,1368.25 2250.00,1368.25"/>
    </edge>
    <edge id=":n13.100_0" function="internal">
        <lane id=":n13.100_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2328.25,1470.00 2328.25,1470.00"/>
    </edge>
    <edge id=":n13.100_1" function="internal">
        <lane id=":n13.100_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2331.75,1470.00 2331.75,1470.00"/>
    </edge>
    <edge id=":n13.50_0" function="internal">
        <lane id=":n13.50_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2328.25,1420.00 2328.25,1420.00"/>
    </edge>
    <edge id=":n13.50_1" function="internal">
        <lane id=":n13.50_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2331.75,1420.00 2331.75,1420.00"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="passenger" speed="9.31" length="17.43" width="3.50" shape="2208.25,1381.50 2207.65,1376.55 2205.85,1372.83 2202.84,1370.33 2198.63,1369.05"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="passenger" speed="9.73" length="21.37" width="3.50" shape="2208.25,1381.50 2209.08,1375.70 2211.56,1371.56 2215.70,1369.08 2221.50,1368.25"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="2221.50,1371.75 2217.23,1372.36 2214.19,1374.19 2212.36,1377.23 2211.75,1381.50"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" allow="passenger" speed="15.28" length="23.04" width="3.50" shape="2221.50,1371.75 2216.51,1371.42 2210.05,1370.66 2203.59,1369.76 2198.63,1369.05"/>
    </edge>
    <edge id=":n24.100_0" function="internal">
        <lane id=":n24.100_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2208.25,1470.00 2208.25,1470.00"/>
    </edge>
    <edge id=":n24.100_1" function="internal">
        <lane id=":n24.100_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2211.75,1470.00 2211.75,1470.00"/>
    </edge>
    <edge id=":n24.50_0" function="internal">
        <lane id=":n24.50_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2208.25,1420.00 2208.25,1420.00"/>
    </edge>
    <edge id=":n24.50_1" function="internal">
        <lane id=":n24.50_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2211.75,1420.00 2211.75,1420.00"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="passenger" speed="6.36" length="8.47" width="3.50" shape="2331.75,1516.50 2331.42,1518.80 2330.44,1520.44 2328.80,1521.42 2326.50,1521.75"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="passenger" speed="4.08" length="2.82" width="3.50" shape="2326.50,1518.25 2327.27,1518.14 2327.81,1517.81 2328.14,1517.27 2328.25,1516.50"/>
    </edge>
    <edge id=":n34.40_0" function="internal">
        <lane id=":n34.40_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2290.00,1521.75 2290.00,1521.75"/>
    </edge>
    <edge id=":n34.40_1" function="internal">
        <lane id=":n34.40_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2290.00,1518.25 2290.00,1518.25"/>
    </edge>
    <edge id=":n34.80_0" function="internal">
        <lane id=":n34.80_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2250.00,1521.75 2250.00,1521.75"/>
    </edge>
    <edge id=":n34.80_1" function="internal">
        <lane id=":n34.80_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="2250.00,1518.25 2250.00,1518.25"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="passenger" speed="6.36" length="8.47" width="3.50" shape="2213.50,1521.75 2211.20,1521.42 2209.56,1520.44 2208.58,1518.80 2208.25,1516.50"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" allow="passenger" speed="4.08" length="2.82" width="3.50" shape="2211.75,1516.50 2211.86,1517.27 2212.19,1517.81 2212.73,1518.14 2213.50,1518.25"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" allow="passenger" speed="9.73" length="4.23" width="3.50" shape="431.50,-68.25 427.32,-68.85"/>
    </edge>
    <edge id=":s1_4" function="internal">
        <lane id=":s1_4_0" index="0" allow="passenger" speed="9.73" length="17.14" width="3.50" shape="427.32,-68.85 425.70,-69.08 421.56,-71.56 419.08,-75.70 418.25,-81.50"/>
    </edge>
    <edge id=":s1_1" function="internal">
        <lane id=":s1_1_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="421.75,-81.50 422.36,-77.23 424.19,-74.19 427.23,-72.36 431.50,-71.75"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" allow="passenger" speed="9.27" length="17.39" width="3.50" shape="408.62,-69.14 412.83,-70.38 415.84,-72.86 417.65,-76.56 418.25,-81.50"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" allow="passenger" speed="15.28" length="23.04" width="3.50" shape="408.62,-69.14 413.58,-69.82 420.04,-70.69 426.51,-71.43 431.50,-71.75"/>
    </edge>
    <edge id=":s12.40_0" function="internal">
        <lane id=":s12.40_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="460.00,-68.25 460.00,-68.25"/>
    </edge>
    <edge id=":s12.40_1" function="internal">
        <lane id=":s12.40_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="460.00,-71.75 460.00,-71.75"/>
    </edge>
    <edge id=":s12.80_0" function="internal">
        <lane id=":s12.80_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="500.00,-68.25 500.00,-68.25"/>
    </edge>
    <edge id=":s12.80_1" function="internal">
        <lane id=":s12.80_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="500.00,-71.75 500.00,-71.75"/>
    </edge>
    <edge id=":s13.100_0" function="internal">
        <lane id=":s13.100_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="418.25,-170.00 418.25,-170.00"/>
    </edge>
    <edge id=":s13.100_1" function="internal">
        <lane id=":s13.100_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="421.75,-170.00 421.75,-170.00"/>
    </edge>
    <edge id=":s13.50_0" function="internal">
        <lane id=":s13.50_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="418.25,-120.00 418.25,-120.00"/>
    </edge>
    <edge id=":s13.50_1" function="internal">
        <lane id=":s13.50_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="421.75,-120.00 421.75,-120.00"/>
    </edge>
    <edge id=":s2_0" function="internal">
        <lane id=":s2_0_0" index="0" allow="passenger" speed="9.31" length="17.43" width="3.50" shape="541.75,-81.50 542.35,-76.55 544.15,-72.83 547.16,-70.33 551.37,-69.05"/>
    </edge>
    <edge id=":s2_1" function="internal">
        <lane id=":s2_1_0" index="0" allow="passenger" speed="9.73" length="21.37" width="3.50" shape="541.75,-81.50 540.92,-75.70 538.44,-71.56 534.30,-69.08 528.50,-68.25"/>
    </edge>
    <edge id=":s2_2" function="internal">
        <lane id=":s2_2_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="528.50,-71.75 532.77,-72.36 535.81,-74.19 537.64,-77.23 538.25,-81.50"/>
    </edge>
    <edge id=":s2_3" function="internal">
        <lane id=":s2_3_0" index="0" allow="passenger" speed="15.28" length="23.04" width="3.50" shape="528.50,-71.75 533.49,-71.42 539.95,-70.66 546.41,-69.76 551.37,-69.05"/>
    </edge>
    <edge id=":s24.100_0" function="internal">
        <lane id=":s24.100_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="538.25,-170.00 538.25,-170.00"/>
    </edge>
    <edge id=":s24.100_1" function="internal">
        <lane id=":s24.100_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="541.75,-170.00 541.75,-170.00"/>
    </edge>
    <edge id=":s24.50_0" function="internal">
        <lane id=":s24.50_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="538.25,-120.00 538.25,-120.00"/>
    </edge>
    <edge id=":s24.50_1" function="internal">
        <lane id=":s24.50_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="541.75,-120.00 541.75,-120.00"/>
    </edge>
    <edge id=":s3_0" function="internal">
        <lane id=":s3_0_0" index="0" allow="passenger" speed="6.36" length="8.47" width="3.50" shape="418.25,-216.50 418.58,-218.80 419.56,-220.44 421.20,-221.42 423.50,-221.75"/>
    </edge>
    <edge id=":s3_1" function="internal">
        <lane id=":s3_1_0" index="0" allow="passenger" speed="4.08" length="2.82" width="3.50" shape="423.50,-218.25 422.73,-218.14 422.19,-217.81 421.86,-217.27 421.75,-216.50"/>
    </edge>
    <edge id=":s34.40_0" function="internal">
        <lane id=":s34.40_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="460.00,-218.25 460.00,-218.25"/>
    </edge>
    <edge id=":s34.40_1" function="internal">
        <lane id=":s34.40_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="460.00,-221.75 460.00,-221.75"/>
    </edge>
    <edge id=":s34.80_0" function="internal">
        <lane id=":s34.80_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="500.00,-218.25 500.00,-218.25"/>
    </edge>
    <edge id=":s34.80_1" function="internal">
        <lane id=":s34.80_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="500.00,-221.75 500.00,-221.75"/>
    </edge>
    <edge id=":s4_0" function="internal">
        <lane id=":s4_0_0" index="0" allow="passenger" speed="4.08" length="2.82" width="3.50" shape="538.25,-216.50 538.14,-217.27 537.81,-217.81 537.27,-218.14 536.50,-218.25"/>
    </edge>
    <edge id=":s4_1" function="internal">
        <lane id=":s4_1_0" index="0" allow="passenger" speed="6.36" length="8.47" width="3.50" shape="536.50,-221.75 538.80,-221.42 540.44,-220.44 541.42,-218.80 541.75,-216.50"/>
    </edge>
    <edge id=":wb_a.100_0" function="internal">
        <lane id=":wb_a.100_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2600.00,1314.25 2600.00,1314.25"/>
        <lane id=":wb_a.100_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2600.00,1310.75 2600.00,1310.75"/>
        <lane id=":wb_a.100_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2600.00,1307.25 2600.00,1307.25"/>
        <lane id=":wb_a.100_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2600.00,1303.75 2600.00,1303.75"/>
    </edge>
    <edge id=":wb_a.150_0" function="internal">
        <lane id=":wb_a.150_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2550.00,1314.25 2550.00,1314.25"/>
        <lane id=":wb_a.150_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2550.00,1310.75 2550.00,1310.75"/>
        <lane id=":wb_a.150_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2550.00,1307.25 2550.00,1307.25"/>
        <lane id=":wb_a.150_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2550.00,1303.75 2550.00,1303.75"/>
    </edge>
    <edge id=":wb_a.50_0" function="internal">
        <lane id=":wb_a.50_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.00,1314.25 2650.00,1314.25"/>
        <lane id=":wb_a.50_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.00,1310.75 2650.00,1310.75"/>
        <lane id=":wb_a.50_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.00,1307.25 2650.00,1307.25"/>
        <lane id=":wb_a.50_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2650.00,1303.75 2650.00,1303.75"/>
    </edge>
    <edge id=":wb_b.100_0" function="internal">
        <lane id=":wb_b.100_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2400.00,1314.25 2400.00,1314.25"/>
        <lane id=":wb_b.100_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2400.00,1310.75 2400.00,1310.75"/>
        <lane id=":wb_b.100_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2400.00,1307.25 2400.00,1307.25"/>
        <lane id=":wb_b.100_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2400.00,1303.75 2400.00,1303.75"/>
    </edge>
    <edge id=":wb_b.150_0" function="internal">
        <lane id=":wb_b.150_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2350.00,1314.25 2350.00,1314.25"/>
        <lane id=":wb_b.150_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2350.00,1310.75 2350.00,1310.75"/>
        <lane id=":wb_b.150_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2350.00,1307.25 2350.00,1307.25"/>
        <lane id=":wb_b.150_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2350.00,1303.75 2350.00,1303.75"/>
    </edge>
    <edge id=":wb_b.200_0" function="internal">
        <lane id=":wb_b.200_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2300.00,1314.25 2300.00,1314.25"/>
        <lane id=":wb_b.200_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2300.00,1310.75 2300.00,1310.75"/>
        <lane id=":wb_b.200_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2300.00,1307.25 2300.00,1307.25"/>
        <lane id=":wb_b.200_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2300.00,1303.75 2300.00,1303.75"/>
    </edge>
    <edge id=":wb_b.250_0" function="internal">
        <lane id=":wb_b.250_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2250.00,1314.25 2250.00,1314.25"/>
        <lane id=":wb_b.250_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2250.00,1310.75 2250.00,1310.75"/>
        <lane id=":wb_b.250_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2250.00,1307.25 2250.00,1307.25"/>
        <lane id=":wb_b.250_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2250.00,1303.75 2250.00,1303.75"/>
    </edge>
    <edge id=":wb_b.300_0" function="internal">
        <lane id=":wb_b.300_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2200.00,1314.25 2200.00,1314.25"/>
        <lane id=":wb_b.300_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2200.00,1310.75 2200.00,1310.75"/>
        <lane id=":wb_b.300_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2200.00,1307.25 2200.00,1307.25"/>
        <lane id=":wb_b.300_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2200.00,1303.75 2200.00,1303.75"/>
    </edge>
    <edge id=":wb_b.350_0" function="internal">
        <lane id=":wb_b.350_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2150.00,1314.25 2150.00,1314.25"/>
        <lane id=":wb_b.350_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2150.00,1310.75 2150.00,1310.75"/>
        <lane id=":wb_b.350_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2150.00,1307.25 2150.00,1307.25"/>
        <lane id=":wb_b.350_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2150.00,1303.75 2150.00,1303.75"/>
    </edge>
    <edge id=":wb_b.400_0" function="internal">
        <lane id=":wb_b.400_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2100.00,1314.25 2100.00,1314.25"/>
        <lane id=":wb_b.400_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2100.00,1310.75 2100.00,1310.75"/>
        <lane id=":wb_b.400_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2100.00,1307.25 2100.00,1307.25"/>
        <lane id=":wb_b.400_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2100.00,1303.75 2100.00,1303.75"/>
    </edge>
    <edge id=":wb_b.50_0" function="internal">
        <lane id=":wb_b.50_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2450.00,1314.25 2450.00,1314.25"/>
        <lane id=":wb_b.50_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2450.00,1310.75 2450.00,1310.75"/>
        <lane id=":wb_b.50_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2450.00,1307.25 2450.00,1307.25"/>
        <lane id=":wb_b.50_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2450.00,1303.75 2450.00,1303.75"/>
    </edge>
    <edge id=":wb_c.1037_0" function="internal">
        <lane id=":wb_c.1037_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,783.69 1335.75,783.69"/>
        <lane id=":wb_c.1037_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,783.69 1339.25,783.69"/>
        <lane id=":wb_c.1037_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,783.69 1342.75,783.69"/>
        <lane id=":wb_c.1037_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,783.69 1346.25,783.69"/>
    </edge>
    <edge id=":wb_c.1087_0" function="internal">
        <lane id=":wb_c.1087_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,734.30 1335.75,734.30"/>
        <lane id=":wb_c.1087_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,734.30 1339.25,734.30"/>
        <lane id=":wb_c.1087_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,734.30 1342.75,734.30"/>
        <lane id=":wb_c.1087_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,734.30 1346.25,734.30"/>
    </edge>
    <edge id=":wb_c.1136_0" function="internal">
        <lane id=":wb_c.1136_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,684.90 1335.75,684.90"/>
        <lane id=":wb_c.1136_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,684.90 1339.25,684.90"/>
        <lane id=":wb_c.1136_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,684.90 1342.75,684.90"/>
        <lane id=":wb_c.1136_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,684.90 1346.25,684.90"/>
    </edge>
    <edge id=":wb_c.1185_0" function="internal">
        <lane id=":wb_c.1185_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,635.51 1335.75,635.51"/>
        <lane id=":wb_c.1185_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,635.51 1339.25,635.51"/>
        <lane id=":wb_c.1185_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,635.51 1342.75,635.51"/>
        <lane id=":wb_c.1185_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,635.51 1346.25,635.51"/>
    </edge>
    <edge id=":wb_c.1235_0" function="internal">
        <lane id=":wb_c.1235_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,586.11 1335.75,586.11"/>
        <lane id=":wb_c.1235_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,586.11 1339.25,586.11"/>
        <lane id=":wb_c.1235_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,586.11 1342.75,586.11"/>
        <lane id=":wb_c.1235_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,586.11 1346.25,586.11"/>
    </edge>
    <edge id=":wb_c.1284_0" function="internal">
        <lane id=":wb_c.1284_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,536.72 1335.75,536.72"/>
        <lane id=":wb_c.1284_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,536.72 1339.25,536.72"/>
        <lane id=":wb_c.1284_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,536.72 1342.75,536.72"/>
        <lane id=":wb_c.1284_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,536.72 1346.25,536.72"/>
    </edge>
    <edge id=":wb_c.1334_0" function="internal">
        <lane id=":wb_c.1334_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,487.32 1335.75,487.32"/>
        <lane id=":wb_c.1334_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,487.32 1339.25,487.32"/>
        <lane id=":wb_c.1334_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,487.32 1342.75,487.32"/>
        <lane id=":wb_c.1334_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,487.32 1346.25,487.32"/>
    </edge>
    <edge id=":wb_c.1383_0" function="internal">
        <lane id=":wb_c.1383_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1335.58,438.20 1335.58,437.94"/>
        <lane id=":wb_c.1383_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1339.08,438.12 1339.08,437.83"/>
        <lane id=":wb_c.1383_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1342.58,438.04 1342.57,437.73"/>
        <lane id=":wb_c.1383_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1346.08,437.96 1346.07,437.62"/>
    </edge>
    <edge id=":wb_c.1432_0" function="internal">
        <lane id=":wb_c.1432_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1331.54,389.60 1331.50,389.33"/>
        <lane id=":wb_c.1432_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1335.01,389.12 1334.97,388.83"/>
        <lane id=":wb_c.1432_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1338.47,388.64 1338.43,388.33"/>
        <lane id=":wb_c.1432_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1341.94,388.16 1341.90,387.84"/>
    </edge>
    <edge id=":wb_c.148_0" function="internal">
        <lane id=":wb_c.148_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1901.81,1314.25 1901.81,1314.25"/>
        <lane id=":wb_c.148_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1901.81,1310.75 1901.81,1310.75"/>
        <lane id=":wb_c.148_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1901.81,1307.25 1901.81,1307.25"/>
        <lane id=":wb_c.148_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1901.81,1303.75 1901.81,1303.75"/>
    </edge>
    <edge id=":wb_c.1482_0" function="internal">
        <lane id=":wb_c.1482_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1322.09,341.73 1322.02,341.47"/>
        <lane id=":wb_c.1482_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1325.48,340.87 1325.41,340.59"/>
        <lane id=":wb_c.1482_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1328.87,340.02 1328.80,339.72"/>
        <lane id=":wb_c.1482_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1332.27,339.16 1332.19,338.84"/>
    </edge>
    <edge id=":wb_c.1531_0" function="internal">
        <lane id=":wb_c.1531_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1307.34,295.23 1307.25,295.01"/>
        <lane id=":wb_c.1531_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1310.61,294.00 1310.52,293.75"/>
        <lane id=":wb_c.1531_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1313.89,292.77 1313.78,292.48"/>
        <lane id=":wb_c.1531_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1317.17,291.55 1317.04,291.21"/>
    </edge>
    <edge id=":wb_c.1581_0" function="internal">
        <lane id=":wb_c.1581_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1287.49,250.68 1287.37,250.44"/>
        <lane id=":wb_c.1581_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1290.61,249.09 1290.48,248.83"/>
        <lane id=":wb_c.1581_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1293.73,247.50 1293.58,247.22"/>
        <lane id=":wb_c.1581_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1296.84,245.91 1296.69,245.61"/>
    </edge>
    <edge id=":wb_c.1630_0" function="internal">
        <lane id=":wb_c.1630_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1262.78,208.60 1262.64,208.40"/>
        <lane id=":wb_c.1630_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1265.70,206.68 1265.55,206.44"/>
        <lane id=":wb_c.1630_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1268.62,204.75 1268.45,204.49"/>
        <lane id=":wb_c.1630_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1271.54,202.82 1271.35,202.54"/>
    </edge>
    <edge id=":wb_c.1679_0" function="internal">
        <lane id=":wb_c.1679_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1233.54,169.59 1233.35,169.37"/>
        <lane id=":wb_c.1679_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1236.22,167.34 1236.03,167.11"/>
        <lane id=":wb_c.1679_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1238.90,165.09 1238.70,164.86"/>
        <lane id=":wb_c.1679_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1241.58,162.84 1241.37,162.60"/>
    </edge>
    <edge id=":wb_c.1729_0" function="internal">
        <lane id=":wb_c.1729_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1200.09,134.06 1199.88,133.86"/>
        <lane id=":wb_c.1729_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1202.51,131.53 1202.30,131.33"/>
        <lane id=":wb_c.1729_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1204.93,129.00 1204.71,128.79"/>
        <lane id=":wb_c.1729_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1207.34,126.47 1207.12,126.25"/>
    </edge>
    <edge id=":wb_c.1778_0" function="internal">
        <lane id=":wb_c.1778_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1162.88,102.47 1162.69,102.33"/>
        <lane id=":wb_c.1778_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1165.01,99.70 1164.79,99.53"/>
        <lane id=":wb_c.1778_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1167.14,96.92 1166.89,96.73"/>
        <lane id=":wb_c.1778_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1169.27,94.15 1168.99,93.93"/>
    </edge>
    <edge id=":wb_c.1828_0" function="internal">
        <lane id=":wb_c.1828_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1122.40,75.28 1122.17,75.15"/>
        <lane id=":wb_c.1828_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1124.20,72.28 1123.95,72.13"/>
        <lane id=":wb_c.1828_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1126.00,69.28 1125.73,69.12"/>
        <lane id=":wb_c.1828_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1127.80,66.27 1127.51,66.10"/>
    </edge>
    <edge id=":wb_c.1877_0" function="internal">
        <lane id=":wb_c.1877_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1079.13,52.77 1078.89,52.66"/>
        <lane id=":wb_c.1877_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1080.58,49.58 1080.32,49.47"/>
        <lane id=":wb_c.1877_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1082.03,46.40 1081.75,46.27"/>
        <lane id=":wb_c.1877_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1083.48,43.21 1083.17,43.07"/>
    </edge>
    <edge id=":wb_c.1926_0" function="internal">
        <lane id=":wb_c.1926_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1033.60,35.24 1033.36,35.16"/>
        <lane id=":wb_c.1926_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1034.69,31.91 1034.42,31.82"/>
        <lane id=":wb_c.1926_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1035.78,28.58 1035.48,28.49"/>
        <lane id=":wb_c.1926_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1036.86,25.26 1036.54,25.15"/>
    </edge>
    <edge id=":wb_c.1976_0" function="internal">
        <lane id=":wb_c.1976_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="986.39,22.90 986.16,22.85"/>
        <lane id=":wb_c.1976_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="987.11,19.47 986.84,19.42"/>
        <lane id=":wb_c.1976_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="987.82,16.05 987.51,15.98"/>
        <lane id=":wb_c.1976_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="988.54,12.62 988.19,12.55"/>
    </edge>
    <edge id=":wb_c.198_0" function="internal">
        <lane id=":wb_c.198_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1852.42,1314.25 1852.42,1314.25"/>
        <lane id=":wb_c.198_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1852.42,1310.75 1852.42,1310.75"/>
        <lane id=":wb_c.198_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1852.42,1307.25 1852.42,1307.25"/>
        <lane id=":wb_c.198_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1852.42,1303.75 1852.42,1303.75"/>
    </edge>
    <edge id=":wb_c.2025_0" function="internal">
        <lane id=":wb_c.2025_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="938.14,15.92 937.88,15.90"/>
        <lane id=":wb_c.2025_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="938.45,12.44 938.17,12.41"/>
        <lane id=":wb_c.2025_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="938.76,8.95 938.46,8.92"/>
        <lane id=":wb_c.2025_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="939.08,5.46 938.74,5.44"/>
    </edge>
    <edge id=":wb_c.2075_0" function="internal">
        <lane id=":wb_c.2075_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="889.12,14.25 889.12,14.25"/>
        <lane id=":wb_c.2075_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="889.12,10.75 889.12,10.75"/>
        <lane id=":wb_c.2075_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="889.12,7.25 889.12,7.25"/>
        <lane id=":wb_c.2075_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="889.12,3.75 889.12,3.75"/>
    </edge>
    <edge id=":wb_c.2124_0" function="internal">
        <lane id=":wb_c.2124_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="839.72,14.25 839.72,14.25"/>
        <lane id=":wb_c.2124_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="839.72,10.75 839.72,10.75"/>
        <lane id=":wb_c.2124_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="839.72,7.25 839.72,7.25"/>
        <lane id=":wb_c.2124_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="839.72,3.75 839.72,3.75"/>
    </edge>
    <edge id=":wb_c.2173_0" function="internal">
        <lane id=":wb_c.2173_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="790.32,14.25 790.32,14.25"/>
        <lane id=":wb_c.2173_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="790.32,10.75 790.32,10.75"/>
        <lane id=":wb_c.2173_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="790.32,7.25 790.32,7.25"/>
        <lane id=":wb_c.2173_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="790.32,3.75 790.32,3.75"/>
    </edge>
    <edge id=":wb_c.2223_0" function="internal">
        <lane id=":wb_c.2223_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="740.93,14.25 740.93,14.25"/>
        <lane id=":wb_c.2223_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="740.93,10.75 740.93,10.75"/>
        <lane id=":wb_c.2223_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="740.93,7.25 740.93,7.25"/>
        <lane id=":wb_c.2223_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="740.93,3.75 740.93,3.75"/>
    </edge>
    <edge id=":wb_c.2272_0" function="internal">
        <lane id=":wb_c.2272_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="691.53,14.25 691.53,14.25"/>
        <lane id=":wb_c.2272_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="691.53,10.75 691.53,10.75"/>
        <lane id=":wb_c.2272_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="691.53,7.25 691.53,7.25"/>
        <lane id=":wb_c.2272_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="691.53,3.75 691.53,3.75"/>
    </edge>
    <edge id=":wb_c.2322_0" function="internal">
        <lane id=":wb_c.2322_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="642.14,14.25 642.14,14.25"/>
        <lane id=":wb_c.2322_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="642.14,10.75 642.14,10.75"/>
        <lane id=":wb_c.2322_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="642.14,7.25 642.14,7.25"/>
        <lane id=":wb_c.2322_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="642.14,3.75 642.14,3.75"/>
    </edge>
    <edge id=":wb_c.2371_0" function="internal">
        <lane id=":wb_c.2371_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="592.74,14.25 592.74,14.25"/>
        <lane id=":wb_c.2371_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="592.74,10.75 592.74,10.75"/>
        <lane id=":wb_c.2371_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="592.74,7.25 592.74,7.25"/>
        <lane id=":wb_c.2371_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="592.74,3.75 592.74,3.75"/>
    </edge>
    <edge id=":wb_c.2420_0" function="internal">
        <lane id=":wb_c.2420_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="543.35,14.25 543.35,14.25"/>
        <lane id=":wb_c.2420_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="543.35,10.75 543.35,10.75"/>
        <lane id=":wb_c.2420_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="543.35,7.25 543.35,7.25"/>
        <lane id=":wb_c.2420_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="543.35,3.75 543.35,3.75"/>
    </edge>
    <edge id=":wb_c.247_0" function="internal">
        <lane id=":wb_c.247_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1803.17,1314.25 1802.86,1314.25"/>
        <lane id=":wb_c.247_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1803.17,1310.75 1802.87,1310.75"/>
        <lane id=":wb_c.247_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1803.17,1307.25 1802.88,1307.25"/>
        <lane id=":wb_c.247_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1803.17,1303.75 1802.88,1303.75"/>
    </edge>
    <edge id=":wb_c.2470_0" function="internal">
        <lane id=":wb_c.2470_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="493.95,14.25 493.95,14.25"/>
        <lane id=":wb_c.2470_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="493.95,10.75 493.95,10.75"/>
        <lane id=":wb_c.2470_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="493.95,7.25 493.95,7.25"/>
        <lane id=":wb_c.2470_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="493.95,3.75 493.95,3.75"/>
    </edge>
    <edge id=":wb_c.2519_0" function="internal">
        <lane id=":wb_c.2519_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="444.56,14.25 444.56,14.25"/>
        <lane id=":wb_c.2519_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="444.56,10.75 444.56,10.75"/>
        <lane id=":wb_c.2519_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="444.56,7.25 444.56,7.25"/>
        <lane id=":wb_c.2519_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="444.56,3.75 444.56,3.75"/>
    </edge>
    <edge id=":wb_c.2569_0" function="internal">
        <lane id=":wb_c.2569_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="395.16,14.25 395.16,14.25"/>
        <lane id=":wb_c.2569_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="395.16,10.75 395.16,10.75"/>
        <lane id=":wb_c.2569_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="395.16,7.25 395.16,7.25"/>
        <lane id=":wb_c.2569_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="395.16,3.75 395.16,3.75"/>
    </edge>
    <edge id=":wb_c.2618_0" function="internal">
        <lane id=":wb_c.2618_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="345.77,14.25 345.77,14.25"/>
        <lane id=":wb_c.2618_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="345.77,10.75 345.77,10.75"/>
        <lane id=":wb_c.2618_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="345.77,7.25 345.77,7.25"/>
        <lane id=":wb_c.2618_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="345.77,3.75 345.77,3.75"/>
    </edge>
    <edge id=":wb_c.2667_0" function="internal">
        <lane id=":wb_c.2667_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="296.37,14.25 296.37,14.25"/>
        <lane id=":wb_c.2667_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="296.37,10.75 296.37,10.75"/>
        <lane id=":wb_c.2667_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="296.37,7.25 296.37,7.25"/>
        <lane id=":wb_c.2667_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="296.37,3.75 296.37,3.75"/>
    </edge>
    <edge id=":wb_c.2717_0" function="internal">
        <lane id=":wb_c.2717_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="246.98,14.25 246.98,14.25"/>
        <lane id=":wb_c.2717_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="246.98,10.75 246.98,10.75"/>
        <lane id=":wb_c.2717_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="246.98,7.25 246.98,7.25"/>
        <lane id=":wb_c.2717_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="246.98,3.75 246.98,3.75"/>
    </edge>
    <edge id=":wb_c.2766_0" function="internal">
        <lane id=":wb_c.2766_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="197.58,14.25 197.58,14.25"/>
        <lane id=":wb_c.2766_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="197.58,10.75 197.58,10.75"/>
        <lane id=":wb_c.2766_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="197.58,7.25 197.58,7.25"/>
        <lane id=":wb_c.2766_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="197.58,3.75 197.58,3.75"/>
    </edge>
    <edge id=":wb_c.2816_0" function="internal">
        <lane id=":wb_c.2816_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="148.19,14.25 148.19,14.25"/>
        <lane id=":wb_c.2816_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="148.19,10.75 148.19,10.75"/>
        <lane id=":wb_c.2816_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="148.19,7.25 148.19,7.25"/>
        <lane id=":wb_c.2816_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="148.19,3.75 148.19,3.75"/>
    </edge>
    <edge id=":wb_c.2865_0" function="internal">
        <lane id=":wb_c.2865_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="98.79,14.25 98.79,14.25"/>
        <lane id=":wb_c.2865_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="98.79,10.75 98.79,10.75"/>
        <lane id=":wb_c.2865_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="98.79,7.25 98.79,7.25"/>
        <lane id=":wb_c.2865_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="98.79,3.75 98.79,3.75"/>
    </edge>
    <edge id=":wb_c.2914_0" function="internal">
        <lane id=":wb_c.2914_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="49.40,14.25 49.40,14.25"/>
        <lane id=":wb_c.2914_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="49.40,10.75 49.40,10.75"/>
        <lane id=":wb_c.2914_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="49.40,7.25 49.40,7.25"/>
        <lane id=":wb_c.2914_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="49.40,3.75 49.40,3.75"/>
    </edge>
    <edge id=":wb_c.296_0" function="internal">
        <lane id=":wb_c.296_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1753.36,1311.90 1753.02,1311.87"/>
        <lane id=":wb_c.296_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1753.69,1308.42 1753.38,1308.39"/>
        <lane id=":wb_c.296_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1754.02,1304.93 1753.74,1304.90"/>
        <lane id=":wb_c.296_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1754.35,1301.45 1754.11,1301.42"/>
    </edge>
    <edge id=":wb_c.346_0" function="internal">
        <lane id=":wb_c.346_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1704.02,1304.22 1703.66,1304.15"/>
        <lane id=":wb_c.346_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1704.72,1300.79 1704.41,1300.73"/>
        <lane id=":wb_c.346_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1705.42,1297.36 1705.16,1297.31"/>
        <lane id=":wb_c.346_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1706.12,1293.94 1705.91,1293.89"/>
    </edge>
    <edge id=":wb_c.395_0" function="internal">
        <lane id=":wb_c.395_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1655.77,1291.28 1655.45,1291.17"/>
        <lane id=":wb_c.395_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1656.85,1287.95 1656.55,1287.85"/>
        <lane id=":wb_c.395_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1657.93,1284.62 1657.66,1284.53"/>
        <lane id=":wb_c.395_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1659.02,1281.29 1658.77,1281.21"/>
    </edge>
    <edge id=":wb_c.445_0" function="internal">
        <lane id=":wb_c.445_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1609.21,1273.23 1608.92,1273.10"/>
        <lane id=":wb_c.445_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1610.64,1270.04 1610.36,1269.91"/>
        <lane id=":wb_c.445_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1612.07,1266.84 1611.80,1266.72"/>
        <lane id=":wb_c.445_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1613.51,1263.65 1613.25,1263.54"/>
    </edge>
    <edge id=":wb_c.49_0" function="internal">
        <lane id=":wb_c.49_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2000.60,1314.25 2000.60,1314.25"/>
        <lane id=":wb_c.49_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2000.60,1310.75 2000.60,1310.75"/>
        <lane id=":wb_c.49_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2000.60,1307.25 2000.60,1307.25"/>
        <lane id=":wb_c.49_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="2000.60,1303.75 2000.60,1303.75"/>
    </edge>
    <edge id=":wb_c.494_0" function="internal">
        <lane id=":wb_c.494_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1564.87,1250.30 1564.58,1250.13"/>
        <lane id=":wb_c.494_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1566.62,1247.27 1566.35,1247.11"/>
        <lane id=":wb_c.494_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1568.38,1244.24 1568.13,1244.10"/>
        <lane id=":wb_c.494_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1570.13,1241.21 1569.91,1241.08"/>
    </edge>
    <edge id=":wb_c.543_0" function="internal">
        <lane id=":wb_c.543_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1523.23,1222.73 1522.94,1222.51"/>
        <lane id=":wb_c.543_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1525.30,1219.91 1525.05,1219.72"/>
        <lane id=":wb_c.543_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1527.37,1217.08 1527.16,1216.92"/>
        <lane id=":wb_c.543_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1529.44,1214.26 1529.26,1214.13"/>
    </edge>
    <edge id=":wb_c.593_0" function="internal">
        <lane id=":wb_c.593_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1484.78,1190.83 1484.53,1190.60"/>
        <lane id=":wb_c.593_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1487.15,1188.26 1486.93,1188.05"/>
        <lane id=":wb_c.593_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1489.53,1185.68 1489.32,1185.49"/>
        <lane id=":wb_c.593_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1491.90,1183.11 1491.71,1182.93"/>
    </edge>
    <edge id=":wb_c.642_0" function="internal">
        <lane id=":wb_c.642_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1450.01,1155.02 1449.78,1154.76"/>
        <lane id=":wb_c.642_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1452.63,1152.71 1452.43,1152.47"/>
        <lane id=":wb_c.642_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1455.26,1150.39 1455.08,1150.19"/>
        <lane id=":wb_c.642_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1457.89,1148.08 1457.73,1147.90"/>
    </edge>
    <edge id=":wb_c.692_0" function="internal">
        <lane id=":wb_c.692_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1419.28,1115.66 1419.08,1115.38"/>
        <lane id=":wb_c.692_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1422.14,1113.64 1421.96,1113.39"/>
        <lane id=":wb_c.692_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1424.99,1111.62 1424.83,1111.39"/>
        <lane id=":wb_c.692_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1427.85,1109.60 1427.71,1109.39"/>
    </edge>
    <edge id=":wb_c.741_0" function="internal">
        <lane id=":wb_c.741_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1392.94,1073.23 1392.77,1072.91"/>
        <lane id=":wb_c.741_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1396.00,1071.53 1395.85,1071.25"/>
        <lane id=":wb_c.741_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1399.06,1069.83 1398.93,1069.59"/>
        <lane id=":wb_c.741_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1402.12,1068.13 1402.01,1067.93"/>
    </edge>
    <edge id=":wb_c.790_0" function="internal">
        <lane id=":wb_c.790_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1371.32,1028.21 1371.18,1027.89"/>
        <lane id=":wb_c.790_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1374.54,1026.85 1374.42,1026.56"/>
        <lane id=":wb_c.790_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1377.77,1025.50 1377.66,1025.24"/>
        <lane id=":wb_c.790_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1381.00,1024.14 1380.91,1023.92"/>
    </edge>
    <edge id=":wb_c.840_0" function="internal">
        <lane id=":wb_c.840_0_0" index="0" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1354.66,981.12 1354.57,980.82"/>
        <lane id=":wb_c.840_0_1" index="1" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1358.01,980.13 1357.93,979.84"/>
        <lane id=":wb_c.840_0_2" index="2" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1361.37,979.14 1361.29,978.86"/>
        <lane id=":wb_c.840_0_3" index="3" allow="passenger" speed="27.78" length="0.30" width="3.50" shape="1364.73,978.15 1364.65,977.87"/>
    </edge>
    <edge id=":wb_c.889_0" function="internal">
        <lane id=":wb_c.889_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1343.15,932.56 1343.08,932.21"/>
        <lane id=":wb_c.889_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1346.59,931.92 1346.53,931.61"/>
        <lane id=":wb_c.889_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1350.03,931.27 1349.98,931.01"/>
        <lane id=":wb_c.889_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1353.47,930.63 1353.43,930.40"/>
    </edge>
    <edge id=":wb_c.939_0" function="internal">
        <lane id=":wb_c.939_0_0" index="0" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1336.93,883.01 1336.90,882.65"/>
        <lane id=":wb_c.939_0_1" index="1" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1340.42,882.74 1340.39,882.43"/>
        <lane id=":wb_c.939_0_2" index="2" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1343.91,882.47 1343.89,882.20"/>
        <lane id=":wb_c.939_0_3" index="3" allow="passenger" speed="27.78" length="0.29" width="3.50" shape="1347.40,882.20 1347.38,881.97"/>
    </edge>
    <edge id=":wb_c.988_0" function="internal">
        <lane id=":wb_c.988_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1335.75,833.09 1335.75,833.09"/>
        <lane id=":wb_c.988_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1339.25,833.09 1339.25,833.09"/>
        <lane id=":wb_c.988_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1342.75,833.09 1342.75,833.09"/>
        <lane id=":wb_c.988_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1346.25,833.09 1346.25,833.09"/>
    </edge>
    <edge id=":wb_c.99_0" function="internal">
        <lane id=":wb_c.99_0_0" index="0" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1951.21,1314.25 1951.21,1314.25"/>
        <lane id=":wb_c.99_0_1" index="1" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1951.21,1310.75 1951.21,1310.75"/>
        <lane id=":wb_c.99_0_2" index="2" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1951.21,1307.25 1951.21,1307.25"/>
        <lane id=":wb_c.99_0_3" index="3" allow="passenger" speed="27.78" length="0.10" width="3.50" shape="1951.21,1303.75 1951.21,1303.75"/>
    </edge>
    <edge id=":wb_entry.130_0" function="internal">
        <lane id=":wb_entry.130_0_0" index="0" allow="passenger" speed="16.67" length="2.05" width="3.50" shape="2091.84,1319.34 2093.74,1320.12"/>
    </edge>
    <edge id=":wb_entry.43_0" function="internal">
        <lane id=":wb_entry.43_0_0" index="0" allow="passenger" speed="16.67" length="0.22" width="3.50" shape="2168.36,1359.75 2168.16,1359.66"/>
    </edge>
    <edge id=":wb_entry.87_0" function="internal">
        <lane id=":wb_entry.87_0_0" index="0" allow="passenger" speed="16.67" length="0.10" width="3.50" shape="2130.00,1339.50 2130.00,1339.50"/>
    </edge>
    <edge id=":wb_exit.137_0" function="internal">
        <lane id=":wb_exit.137_0_0" index="0" allow="passenger" speed="16.67" length="0.23" width="3.50" shape="2374.27,1359.73 2374.05,1359.82"/>
    </edge>
    <edge id=":wb_exit.46_0" function="internal">
        <lane id=":wb_exit.46_0_0" index="0" allow="passenger" speed="16.67" length="2.04" width="3.50" shape="2453.92,1320.20 2455.73,1319.27"/>
    </edge>
    <edge id=":wb_exit.91_0" function="internal">
        <lane id=":wb_exit.91_0_0" index="0" allow="passenger" speed="16.67" length="0.10" width="3.50" shape="2415.00,1339.50 2415.00,1339.50"/>
    </edge>
    <edge id=":wb_off_0" function="internal">
        <lane id=":wb_off_0_0" index="0" allow="passenger" speed="22.23" length="24.45" width="3.50" shape="2477.67,1314.25 2469.54,1314.98 2463.14,1316.69 2458.11,1318.65 2454.11,1320.14"/>
    </edge>
    <edge id=":wb_off_1" function="internal">
        <lane id=":wb_off_1_0" index="0" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="2477.67,1314.25 2451.26,1314.25"/>
        <lane id=":wb_off_1_1" index="1" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="2477.67,1310.75 2451.26,1310.75"/>
        <lane id=":wb_off_1_2" index="2" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="2477.67,1307.25 2451.26,1307.25"/>
        <lane id=":wb_off_1_3" index="3" allow="passenger" speed="27.78" length="26.40" width="3.50" shape="2477.67,1303.75 2451.26,1303.75"/>
    </edge>
    <edge id=":wb_on_0" function="internal">
        <lane id=":wb_on_0_0" index="0" allow="passenger" speed="22.23" length="24.60" width="3.50" shape="2093.55,1320.04 2089.68,1318.33 2084.76,1316.43 2078.48,1314.89 2070.52,1314.25"/>
        <lane id=":wb_on_0_1" index="1" allow="passenger" speed="22.23" length="24.60" width="3.50" shape="2093.55,1320.04 2089.75,1317.78 2084.96,1314.68 2078.71,1311.93 2070.52,1310.75"/>
    </edge>
    <edge id=":wb_on_2" function="internal">
        <lane id=":wb_on_2_0" index="0" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="2096.38,1314.25 2070.52,1314.25"/>
        <lane id=":wb_on_2_1" index="1" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="2096.38,1310.75 2070.52,1310.75"/>
        <lane id=":wb_on_2_2" index="2" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="2096.38,1307.25 2070.52,1307.25"/>
        <lane id=":wb_on_2_3" index="3" allow="passenger" speed="27.78" length="25.86" width="3.50" shape="2096.38,1303.75 2070.52,1303.75"/>
    </edge>

    <edge id="-n12" from="n2" to="n12.80" priority="3">
        <lane id="-n12_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="2221.50,1368.25 2250.00,1368.25"/>
    </edge>
    <edge id="-n12.40" from="n12.80" to="n12.40" priority="3">
        <lane id="-n12.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="2250.00,1368.25 2290.00,1368.25"/>
    </edge>
    <edge id="-n12.80" from="n12.40" to="n1" priority="3">
        <lane id="-n12.80_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="2290.00,1368.25 2318.50,1368.25"/>
    </edge>
    <edge id="-n13" from="n3" to="n13.100" priority="3">
        <lane id="-n13_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="2328.25,1516.50 2328.25,1470.00"/>
    </edge>
    <edge id="-n13.100" from="n13.50" to="n1" priority="3">
        <lane id="-n13.100_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="2328.25,1420.00 2328.25,1381.50"/>
    </edge>
    <edge id="-n13.50" from="n13.100" to="n13.50" priority="3">
        <lane id="-n13.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="2328.25,1470.00 2328.25,1420.00"/>
    </edge>
    <edge id="-n24" from="n4" to="n24.100" priority="3">
        <lane id="-n24_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="2208.25,1516.50 2208.25,1470.00"/>
    </edge>
    <edge id="-n24.100" from="n24.50" to="n2" priority="3">
        <lane id="-n24.100_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="2208.25,1420.00 2208.25,1381.50"/>
    </edge>
    <edge id="-n24.50" from="n24.100" to="n24.50" priority="3">
        <lane id="-n24.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="2208.25,1470.00 2208.25,1420.00"/>
    </edge>
    <edge id="-n34" from="n4" to="n34.80" priority="3">
        <lane id="-n34_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="2213.50,1518.25 2250.00,1518.25"/>
    </edge>
    <edge id="-n34.40" from="n34.80" to="n34.40" priority="3">
        <lane id="-n34.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="2250.00,1518.25 2290.00,1518.25"/>
    </edge>
    <edge id="-n34.80" from="n34.40" to="n3" priority="3">
        <lane id="-n34.80_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="2290.00,1518.25 2326.50,1518.25"/>
    </edge>
    <edge id="-s12" from="s2" to="s12.80" priority="3">
        <lane id="-s12_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="528.50,-68.25 500.00,-68.25"/>
    </edge>
    <edge id="-s12.40" from="s12.80" to="s12.40" priority="3">
        <lane id="-s12.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="500.00,-68.25 460.00,-68.25"/>
    </edge>
    <edge id="-s12.80" from="s12.40" to="s1" priority="3">
        <lane id="-s12.80_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="460.00,-68.25 431.50,-68.25"/>
    </edge>
    <edge id="-s13" from="s3" to="s13.100" priority="3">
        <lane id="-s13_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="421.75,-216.50 421.75,-170.00"/>
    </edge>
    <edge id="-s13.100" from="s13.50" to="s1" priority="3">
        <lane id="-s13.100_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="421.75,-120.00 421.75,-81.50"/>
    </edge>
    <edge id="-s13.50" from="s13.100" to="s13.50" priority="3">
        <lane id="-s13.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="421.75,-170.00 421.75,-120.00"/>
    </edge>
    <edge id="-s24" from="s4" to="s24.100" priority="3">
        <lane id="-s24_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="541.75,-216.50 541.75,-170.00"/>
    </edge>
    <edge id="-s24.100" from="s24.50" to="s2" priority="3">
        <lane id="-s24.100_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="541.75,-120.00 541.75,-81.50"/>
    </edge>
    <edge id="-s24.50" from="s24.100" to="s24.50" priority="3">
        <lane id="-s24.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="541.75,-170.00 541.75,-120.00"/>
    </edge>
    <edge id="-s34" from="s4" to="s34.80" priority="3">
        <lane id="-s34_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="536.50,-218.25 500.00,-218.25"/>
    </edge>
    <edge id="-s34.40" from="s34.80" to="s34.40" priority="3">
        <lane id="-s34.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="500.00,-218.25 460.00,-218.25"/>
    </edge>
    <edge id="-s34.80" from="s34.40" to="s3" priority="3">
        <lane id="-s34.80_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="460.00,-218.25 423.50,-218.25"/>
    </edge>
    <edge id="eb_a" from="eb0" to="eb_a.50" priority="10" spreadType="center">
        <lane id="eb_a_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="0.00,-14.25 50.00,-14.25"/>
        <lane id="eb_a_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="0.00,-10.75 50.00,-10.75"/>
        <lane id="eb_a_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="0.00,-7.25 50.00,-7.25"/>
        <lane id="eb_a_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="0.00,-3.75 50.00,-3.75"/>
    </edge>
    <edge id="eb_a.100" from="eb_a.100" to="eb_a.150" priority="10" spreadType="center">
        <lane id="eb_a.100_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="100.00,-14.25 150.00,-14.25"/>
        <lane id="eb_a.100_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="100.00,-10.75 150.00,-10.75"/>
        <lane id="eb_a.100_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="100.00,-7.25 150.00,-7.25"/>
        <lane id="eb_a.100_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="100.00,-3.75 150.00,-3.75"/>
    </edge>
    <edge id="eb_a.150" from="eb_a.150" to="eb_a.200" priority="10" spreadType="center">
        <lane id="eb_a.150_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="150.00,-14.25 200.00,-14.25"/>
        <lane id="eb_a.150_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="150.00,-10.75 200.00,-10.75"/>
        <lane id="eb_a.150_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="150.00,-7.25 200.00,-7.25"/>
        <lane id="eb_a.150_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="150.00,-3.75 200.00,-3.75"/>
    </edge>
    <edge id="eb_a.200" from="eb_a.200" to="eb_off" priority="10" spreadType="center">
        <lane id="eb_a.200_0" index="0" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="200.00,-14.25 272.33,-14.25"/>
        <lane id="eb_a.200_1" index="1" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="200.00,-10.75 272.33,-10.75"/>
        <lane id="eb_a.200_2" index="2" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="200.00,-7.25 272.33,-7.25"/>
        <lane id="eb_a.200_3" index="3" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="200.00,-3.75 272.33,-3.75"/>
    </edge>
    <edge id="eb_a.50" from="eb_a.50" to="eb_a.100" priority="10" spreadType="center">
        <lane id="eb_a.50_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="50.00,-14.25 100.00,-14.25"/>
        <lane id="eb_a.50_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="50.00,-10.75 100.00,-10.75"/>
        <lane id="eb_a.50_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="50.00,-7.25 100.00,-7.25"/>
        <lane id="eb_a.50_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="50.00,-3.75 100.00,-3.75"/>
    </edge>
    <edge id="eb_b" from="eb_off" to="eb_b.50" priority="10" spreadType="center">
        <lane id="eb_b_0" index="0" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="298.74,-14.25 300.00,-14.25"/>
        <lane id="eb_b_1" index="1" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="298.74,-10.75 300.00,-10.75"/>
        <lane id="eb_b_2" index="2" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="298.74,-7.25 300.00,-7.25"/>
        <lane id="eb_b_3" index="3" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="298.74,-3.75 300.00,-3.75"/>
    </edge>
    <edge id="eb_b.100" from="eb_b.100" to="eb_b.150" priority="10" spreadType="center">
        <lane id="eb_b.100_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="350.00,-14.25 400.00,-14.25"/>
        <lane id="eb_b.100_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="350.00,-10.75 400.00,-10.75"/>
        <lane id="eb_b.100_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="350.00,-7.25 400.00,-7.25"/>
        <lane id="eb_b.100_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="350.00,-3.75 400.00,-3.75"/>
    </edge>
    <edge id="eb_b.150" from="eb_b.150" to="eb_b.200" priority="10" spreadType="center">
        <lane id="eb_b.150_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="400.00,-14.25 450.00,-14.25"/>
        <lane id="eb_b.150_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="400.00,-10.75 450.00,-10.75"/>
        <lane id="eb_b.150_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="400.00,-7.25 450.00,-7.25"/>
        <lane id="eb_b.150_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="400.00,-3.75 450.00,-3.75"/>
    </edge>
    <edge id="eb_b.200" from="eb_b.200" to="eb_b.250" priority="10" spreadType="center">
        <lane id="eb_b.200_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="450.00,-14.25 500.00,-14.25"/>
        <lane id="eb_b.200_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="450.00,-10.75 500.00,-10.75"/>
        <lane id="eb_b.200_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="450.00,-7.25 500.00,-7.25"/>
        <lane id="eb_b.200_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="450.00,-3.75 500.00,-3.75"/>
    </edge>
    <edge id="eb_b.250" from="eb_b.250" to="eb_b.300" priority="10" spreadType="center">
        <lane id="eb_b.250_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="500.00,-14.25 550.00,-14.25"/>
        <lane id="eb_b.250_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="500.00,-10.75 550.00,-10.75"/>
        <lane id="eb_b.250_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="500.00,-7.25 550.00,-7.25"/>
        <lane id="eb_b.250_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="500.00,-3.75 550.00,-3.75"/>
    </edge>
    <edge id="eb_b.300" from="eb_b.300" to="eb_b.350" priority="10" spreadType="center">
        <lane id="eb_b.300_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="550.00,-14.25 600.00,-14.25"/>
        <lane id="eb_b.300_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="550.00,-10.75 600.00,-10.75"/>
        <lane id="eb_b.300_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="550.00,-7.25 600.00,-7.25"/>
        <lane id="eb_b.300_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="550.00,-3.75 600.00,-3.75"/>
    </edge>
    <edge id="eb_b.350" from="eb_b.350" to="eb_b.400" priority="10" spreadType="center">
        <lane id="eb_b.350_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="600.00,-14.25 650.00,-14.25"/>
        <lane id="eb_b.350_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="600.00,-10.75 650.00,-10.75"/>
        <lane id="eb_b.350_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="600.00,-7.25 650.00,-7.25"/>
        <lane id="eb_b.350_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="600.00,-3.75 650.00,-3.75"/>
    </edge>
    <edge id="eb_b.400" from="eb_b.400" to="eb_on" priority="10" spreadType="center">
        <lane id="eb_b.400_0" index="0" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="650.00,-14.25 653.62,-14.25"/>
        <lane id="eb_b.400_1" index="1" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="650.00,-10.75 653.62,-10.75"/>
        <lane id="eb_b.400_2" index="2" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="650.00,-7.25 653.62,-7.25"/>
        <lane id="eb_b.400_3" index="3" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="650.00,-3.75 653.62,-3.75"/>
    </edge>
    <edge id="eb_b.50" from="eb_b.50" to="eb_b.100" priority="10" spreadType="center">
        <lane id="eb_b.50_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="300.00,-14.25 350.00,-14.25"/>
        <lane id="eb_b.50_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="300.00,-10.75 350.00,-10.75"/>
        <lane id="eb_b.50_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="300.00,-7.25 350.00,-7.25"/>
        <lane id="eb_b.50_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="300.00,-3.75 350.00,-3.75"/>
    </edge>
    <edge id="eb_c" from="eb_on" to="eb_c.49" priority="10" spreadType="center">
        <lane id="eb_c_0" index="0" allow="passenger" speed="27.78" length="69.90" width="3.50" shape="679.48,-14.25 749.38,-14.25"/>
        <lane id="eb_c_1" index="1" allow="passenger" speed="27.78" length="69.90" width="3.50" shape="679.48,-10.75 749.38,-10.75"/>
        <lane id="eb_c_2" index="2" allow="passenger" speed="27.78" length="69.90" width="3.50" shape="679.48,-7.25 749.38,-7.25"/>
        <lane id="eb_c_3" index="3" allow="passenger" speed="27.78" length="69.90" width="3.50" shape="679.48,-3.75 749.38,-3.75"/>
    </edge>
    <edge id="eb_c.1037" from="eb_c.1037" to="eb_c.1086" priority="10" spreadType="center">
        <lane id="eb_c.1037_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1364.25,566.09 1364.25,615.48"/>
        <lane id="eb_c.1037_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1360.75,566.09 1360.75,615.48"/>
        <lane id="eb_c.1037_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1357.25,566.09 1357.25,615.48"/>
        <lane id="eb_c.1037_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1353.75,566.09 1353.75,615.48"/>
    </edge>
    <edge id="eb_c.1086" from="eb_c.1086" to="eb_c.1136" priority="10" spreadType="center">
        <lane id="eb_c.1086_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1364.25,615.48 1364.25,664.86"/>
        <lane id="eb_c.1086_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1360.75,615.48 1360.75,664.86"/>
        <lane id="eb_c.1086_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1357.25,615.48 1357.25,664.86"/>
        <lane id="eb_c.1086_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1353.75,615.48 1353.75,664.86"/>
    </edge>
    <edge id="eb_c.1136" from="eb_c.1136" to="eb_c.1185" priority="10" spreadType="center">
        <lane id="eb_c.1136_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1364.25,664.86 1364.25,714.24"/>
        <lane id="eb_c.1136_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1360.75,664.86 1360.75,714.24"/>
        <lane id="eb_c.1136_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1357.25,664.86 1357.25,714.24"/>
        <lane id="eb_c.1136_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1353.75,664.86 1353.75,714.24"/>
    </edge>
    <edge id="eb_c.1185" from="eb_c.1185" to="eb_c.1235" priority="10" spreadType="center">
        <lane id="eb_c.1185_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1364.25,714.24 1364.25,763.63"/>
        <lane id="eb_c.1185_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1360.75,714.24 1360.75,763.63"/>
        <lane id="eb_c.1185_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1357.25,714.24 1357.25,763.63"/>
        <lane id="eb_c.1185_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1353.75,714.24 1353.75,763.63"/>
    </edge>
    <edge id="eb_c.1235" from="eb_c.1235" to="eb_c.1284" priority="10" spreadType="center">
        <lane id="eb_c.1235_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1364.25,763.63 1364.25,813.02"/>
        <lane id="eb_c.1235_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1360.75,763.63 1360.75,813.02"/>
        <lane id="eb_c.1235_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1357.25,763.63 1357.25,813.02"/>
        <lane id="eb_c.1235_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1353.75,763.63 1353.75,813.02"/>
    </edge>
    <edge id="eb_c.1284" from="eb_c.1284" to="eb_c.1333" priority="10" spreadType="center" shape="1359.00,813.02 1359.00,851.96 1359.07,857.83 1359.18,862.40">
        <lane id="eb_c.1284_0" index="0" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="1364.25,813.02 1364.25,851.95 1364.32,857.74 1364.42,862.12"/>
        <lane id="eb_c.1284_1" index="1" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="1360.75,813.02 1360.75,851.96 1360.82,857.80 1360.93,862.21"/>
        <lane id="eb_c.1284_2" index="2" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="1357.25,813.02 1357.25,851.96 1357.32,857.86 1357.43,862.29"/>
        <lane id="eb_c.1284_3" index="3" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="1353.75,813.02 1353.75,851.97 1353.82,857.92 1353.93,862.38"/>
    </edge>
    <edge id="eb_c.1333" from="eb_c.1333" to="eb_c.1383" priority="10" spreadType="center" shape="1359.18,862.40 1359.28,865.65 1359.43,869.56 1359.73,875.42 1360.11,881.28 1360.57,887.14 1361.10,892.98 1361.71,898.82 1362.40,904.65 1362.90,908.53 1363.32,911.58">
        <lane id="eb_c.1333_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1364.43,862.39 1364.53,865.47 1364.67,869.32 1364.97,875.12 1365.35,880.90 1365.80,886.70 1366.33,892.47 1366.93,898.24 1367.61,904.01 1368.10,907.84 1368.50,910.72"/>
        <lane id="eb_c.1333_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1360.93,862.50 1361.03,865.59 1361.18,869.48 1361.48,875.32 1361.86,881.15 1362.31,886.99 1362.84,892.81 1363.45,898.63 1364.14,904.44 1364.63,908.30 1365.03,911.19"/>
        <lane id="eb_c.1333_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1357.44,862.60 1357.53,865.71 1357.68,869.64 1357.98,875.52 1358.36,881.41 1358.83,887.29 1359.36,893.15 1359.97,899.01 1360.66,904.86 1361.17,908.76 1361.57,911.67"/>
        <lane id="eb_c.1333_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1353.94,862.71 1354.03,865.83 1354.19,869.80 1354.49,875.72 1354.87,881.66 1355.34,887.58 1355.87,893.49 1356.49,899.40 1357.19,905.29 1357.70,909.22 1358.10,912.15"/>
    </edge>
    <edge id="eb_c.1383" from="eb_c.1383" to="eb_c.1432" priority="10" spreadType="center" shape="1363.32,911.58 1363.72,914.34 1364.31,918.21 1365.25,924.01 1366.28,929.79 1367.38,935.56 1368.56,941.31 1369.81,947.04 1371.14,952.76 1372.07,956.56 1372.94,960.00">
        <lane id="eb_c.1383_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1368.54,910.97 1368.91,913.56 1369.50,917.39 1370.43,923.13 1371.44,928.84 1372.53,934.54 1373.70,940.22 1374.93,945.89 1376.25,951.55 1377.16,955.29 1377.99,958.57"/>
        <lane id="eb_c.1383_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1365.07,911.48 1365.45,914.08 1366.04,917.94 1366.98,923.72 1368.00,929.47 1369.10,935.22 1370.27,940.95 1371.52,946.66 1372.84,952.36 1373.77,956.14 1374.60,959.43"/>
        <lane id="eb_c.1383_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1361.61,911.98 1361.99,914.60 1362.58,918.48 1363.52,924.30 1364.56,930.11 1365.66,935.90 1366.85,941.67 1368.10,947.42 1369.44,953.16 1370.37,956.98 1371.21,960.28"/>
        <lane id="eb_c.1383_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1358.15,912.48 1358.53,915.12 1359.12,919.03 1360.07,924.89 1361.12,930.74 1362.23,936.58 1363.42,942.40 1364.69,948.19 1366.03,953.97 1366.98,957.83 1367.81,961.14"/>
    </edge>
    <edge id="eb_c.1432" from="eb_c.1432" to="eb_c.1482" priority="10" spreadType="center" shape="1372.94,960.00 1373.52,962.25 1374.54,966.03 1376.12,971.68 1377.78,977.31 1379.51,982.92 1380.70,986.65 1381.93,990.36 1383.84,995.92 1385.82,1001.44 1387.91,1007.03">
        <lane id="eb_c.1432_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1378.06,958.83 1378.59,960.90 1379.60,964.63 1381.17,970.23 1382.81,975.79 1384.52,981.35 1385.69,985.03 1386.90,988.68 1388.79,994.18 1390.75,999.63 1392.78,1005.05"/>
        <lane id="eb_c.1432_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1374.67,959.71 1375.21,961.80 1376.23,965.56 1377.80,971.20 1379.46,976.80 1381.18,982.40 1382.36,986.11 1383.59,989.80 1385.49,995.34 1387.46,1000.84 1389.50,1006.28"/>
        <lane id="eb_c.1432_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1371.28,960.58 1371.83,962.70 1372.85,966.50 1374.44,972.16 1376.10,977.82 1377.84,983.44 1379.04,987.19 1380.27,990.92 1382.19,996.50 1384.18,1002.04 1386.22,1007.50"/>
        <lane id="eb_c.1432_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1367.89,961.46 1368.45,963.60 1369.48,967.43 1371.07,973.13 1372.75,978.83 1374.50,984.49 1375.71,988.27 1376.96,992.04 1378.89,997.66 1380.89,1003.25 1382.94,1008.73"/>
    </edge>
    <edge id="eb_c.148" from="eb_c.148" to="eb_c.198" priority="10" spreadType="center">
        <lane id="eb_c.148_0" index="0" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="848.16,-14.25 897.39,-14.25"/>
        <lane id="eb_c.148_1" index="1" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="848.16,-10.75 897.39,-10.75"/>
        <lane id="eb_c.148_2" index="2" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="848.16,-7.25 897.39,-7.25"/>
        <lane id="eb_c.148_3" index="3" allow="passenger" speed="27.78" length="49.23" width="3.50" shape="848.16,-3.75 897.39,-3.75"/>
    </edge>
    <edge id="eb_c.1482" from="eb_c.1482" to="eb_c.1531" priority="10" spreadType="center" shape="1387.91,1007.03 1389.28,1010.59 1390.72,1014.23 1392.94,1019.67 1395.24,1025.07 1397.60,1030.44 1400.04,1035.78 1402.55,1041.09 1405.13,1046.36 1406.89,1049.86 1408.04,1052.10">
        <lane id="eb_c.1482_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1392.86,1005.28 1394.17,1008.68 1395.59,1012.27 1397.79,1017.65 1400.06,1022.99 1402.39,1028.29 1404.80,1033.57 1407.28,1038.81 1409.84,1044.03 1411.57,1047.49 1412.64,1049.57"/>
        <lane id="eb_c.1482_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1389.60,1006.54 1390.91,1009.95 1392.34,1013.58 1394.56,1019.00 1396.85,1024.38 1399.20,1029.72 1401.63,1035.04 1404.13,1040.33 1406.70,1045.58 1408.45,1049.07 1409.53,1051.17"/>
        <lane id="eb_c.1482_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1386.33,1007.80 1387.65,1011.23 1389.10,1014.88 1391.32,1020.34 1393.63,1025.76 1396.00,1031.16 1398.45,1036.52 1400.97,1041.85 1403.56,1047.14 1405.33,1050.65 1406.41,1052.77"/>
        <lane id="eb_c.1482_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1383.06,1009.05 1384.39,1012.50 1385.85,1016.19 1388.09,1021.69 1390.42,1027.15 1392.81,1032.59 1395.28,1037.99 1397.82,1043.37 1400.42,1048.69 1402.21,1052.23 1403.30,1054.36"/>
    </edge>
    <edge id="eb_c.1531" from="eb_c.1531" to="eb_c.1580" priority="10" spreadType="center" shape="1408.04,1052.10 1409.58,1055.08 1411.42,1058.53 1414.23,1063.69 1417.11,1068.80 1420.05,1073.88 1423.07,1078.92 1426.15,1083.92 1429.30,1088.87 1431.43,1092.15 1433.08,1094.64">
        <lane id="eb_c.1531_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1412.77,1049.82 1414.23,1052.64 1416.04,1056.04 1418.82,1061.15 1421.67,1066.20 1424.57,1071.22 1427.56,1076.19 1430.60,1081.13 1433.72,1086.04 1435.82,1089.27 1437.37,1091.62"/>
        <lane id="eb_c.1531_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1409.66,1051.43 1411.13,1054.27 1412.96,1057.70 1415.76,1062.84 1418.63,1067.93 1421.56,1072.99 1424.57,1078.01 1427.63,1082.99 1430.77,1087.93 1432.89,1091.19 1434.46,1093.55"/>
        <lane id="eb_c.1531_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1406.55,1053.04 1408.03,1055.89 1409.88,1059.36 1412.70,1064.54 1415.59,1069.67 1418.54,1074.77 1421.57,1079.83 1424.67,1084.85 1427.83,1089.81 1429.97,1093.11 1431.54,1095.48"/>
        <lane id="eb_c.1531_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1403.44,1054.64 1404.93,1057.52 1406.80,1061.02 1409.64,1066.23 1412.55,1071.40 1415.53,1076.54 1418.58,1081.65 1421.70,1086.71 1424.88,1091.70 1427.04,1095.03 1428.62,1097.42"/>
    </edge>
    <edge id="eb_c.1580" from="eb_c.1580" to="eb_c.1630" priority="10" spreadType="center" shape="1433.08,1094.64 1434.69,1097.04 1436.89,1100.27 1440.26,1105.08 1443.68,1109.85 1447.18,1114.57 1450.73,1119.24 1454.34,1123.86 1458.02,1128.44 1460.50,1131.47 1462.71,1134.11">
        <lane id="eb_c.1580_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1437.52,1091.84 1439.04,1094.10 1441.21,1097.28 1444.54,1102.04 1447.92,1106.76 1451.38,1111.42 1454.89,1116.04 1458.45,1120.60 1462.10,1125.14 1464.55,1128.12 1466.64,1130.63"/>
        <lane id="eb_c.1580_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1434.62,1093.79 1436.14,1096.06 1438.33,1099.27 1441.69,1104.07 1445.09,1108.82 1448.58,1113.52 1452.12,1118.17 1455.71,1122.77 1459.38,1127.34 1461.85,1130.35 1463.96,1132.87"/>
        <lane id="eb_c.1580_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1431.71,1095.74 1433.24,1098.02 1435.45,1101.27 1438.83,1106.09 1442.27,1110.88 1445.78,1115.62 1449.34,1120.31 1452.97,1124.95 1456.66,1129.54 1459.15,1132.59 1461.27,1135.12"/>
        <lane id="eb_c.1580_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1428.80,1097.69 1430.34,1099.98 1432.57,1103.26 1435.98,1108.12 1439.44,1112.94 1442.98,1117.72 1446.57,1122.44 1450.23,1127.12 1453.94,1131.74 1456.45,1134.82 1458.59,1137.37"/>
    </edge>
    <edge id="eb_c.1630" from="eb_c.1630" to="eb_c.1679" priority="10" spreadType="center" shape="1462.71,1134.11 1464.28,1135.96 1466.83,1138.93 1470.71,1143.34 1474.64,1147.70 1478.63,1152.00 1482.68,1156.25 1486.78,1160.45 1490.95,1164.59 1493.75,1167.32 1496.57,1170.02">
        <lane id="eb_c.1630_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1466.81,1130.83 1468.27,1132.55 1470.79,1135.48 1474.63,1139.85 1478.51,1144.16 1482.45,1148.40 1486.46,1152.61 1490.51,1156.75 1494.64,1160.85 1497.40,1163.54 1500.09,1166.13"/>
        <lane id="eb_c.1630_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1464.14,1133.09 1465.61,1134.82 1468.15,1137.78 1472.02,1142.18 1475.93,1146.52 1479.90,1150.80 1483.94,1155.04 1488.02,1159.22 1492.18,1163.34 1494.97,1166.06 1497.67,1168.65"/>
        <lane id="eb_c.1630_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1461.47,1135.36 1462.95,1137.10 1465.51,1140.08 1469.40,1144.50 1473.35,1148.88 1477.36,1153.20 1481.42,1157.46 1485.54,1161.68 1489.72,1165.84 1492.53,1168.58 1495.25,1171.18"/>
        <lane id="eb_c.1630_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1458.80,1137.62 1460.29,1139.37 1462.87,1142.38 1466.79,1146.83 1470.77,1151.24 1474.81,1155.60 1478.90,1159.89 1483.05,1164.15 1487.26,1168.33 1490.10,1171.10 1492.83,1173.71"/>
    </edge>
    <edge id="eb_c.1679" from="eb_c.1679" to="eb_c.1728" priority="10" spreadType="center" shape="1496.57,1170.02 1500.86,1174.03 1505.20,1177.99 1509.60,1181.88 1512.55,1184.45 1515.53,1186.99 1520.04,1190.74 1524.60,1194.44 1529.21,1198.07 1532.31,1200.46 1534.24,1201.92">
        <lane id="eb_c.1679_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1500.26,1166.28 1504.42,1170.17 1508.71,1174.08 1513.07,1177.94 1515.98,1180.47 1518.91,1182.97 1523.37,1186.68 1527.88,1190.34 1532.44,1193.93 1535.50,1196.29 1537.29,1197.64"/>
        <lane id="eb_c.1679_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1497.87,1168.84 1502.05,1172.74 1506.37,1176.69 1510.76,1180.57 1513.69,1183.12 1516.66,1185.65 1521.15,1189.39 1525.69,1193.07 1530.29,1196.69 1533.37,1199.07 1535.18,1200.43"/>
        <lane id="eb_c.1679_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1495.48,1171.40 1499.67,1175.32 1504.03,1179.29 1508.44,1183.19 1511.41,1185.78 1514.40,1188.33 1518.93,1192.09 1523.51,1195.81 1528.13,1199.45 1531.25,1201.85 1533.06,1203.22"/>
        <lane id="eb_c.1679_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1493.09,1173.96 1497.30,1177.89 1501.69,1181.90 1506.13,1185.82 1509.12,1188.43 1512.15,1191.01 1516.71,1194.80 1521.32,1198.54 1525.98,1202.21 1529.12,1204.63 1530.95,1206.02"/>
    </edge>
    <edge id="eb_c.1728" from="eb_c.1728" to="eb_c.1778" priority="10" spreadType="center" shape="1534.24,1201.92 1537.00,1204.00 1540.15,1206.32 1544.92,1209.74 1549.73,1213.11 1554.59,1216.41 1559.49,1219.64 1564.43,1222.81 1569.41,1225.91 1572.76,1227.94 1575.23,1229.42">
        <lane id="eb_c.1728_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1537.52,1197.82 1540.14,1199.79 1543.23,1202.07 1547.96,1205.46 1552.71,1208.79 1557.51,1212.05 1562.35,1215.24 1567.23,1218.37 1572.16,1221.44 1575.47,1223.44 1577.80,1224.84"/>
        <lane id="eb_c.1728_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1535.41,1200.61 1538.05,1202.60 1541.18,1204.90 1545.93,1208.31 1550.72,1211.67 1555.56,1214.96 1560.44,1218.17 1565.36,1221.33 1570.33,1224.42 1573.66,1226.44 1576.00,1227.84"/>
        <lane id="eb_c.1728_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1533.31,1203.41 1535.95,1205.40 1539.12,1207.74 1543.91,1211.17 1548.74,1214.55 1553.62,1217.86 1558.54,1221.11 1563.50,1224.29 1568.49,1227.40 1571.86,1229.44 1574.20,1230.84"/>
        <lane id="eb_c.1728_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1531.20,1206.20 1533.86,1208.21 1537.07,1210.57 1541.88,1214.02 1546.75,1217.43 1551.67,1220.77 1556.63,1224.04 1561.63,1227.25 1566.66,1230.38 1570.05,1232.44 1572.40,1233.85"/>
    </edge>
    <edge id="eb_c.1778" from="eb_c.1778" to="eb_c.1827" priority="10" spreadType="center" shape="1575.23,1229.42 1577.81,1230.94 1581.20,1232.89 1586.31,1235.77 1591.47,1238.58 1596.66,1241.32 1601.88,1243.99 1607.15,1246.60 1612.44,1249.13 1615.99,1250.78 1619.04,1252.16">
        <lane id="eb_c.1778_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1578.02,1224.97 1580.45,1226.40 1583.79,1228.33 1588.85,1231.18 1593.95,1233.95 1599.08,1236.66 1604.24,1239.30 1609.45,1241.88 1614.68,1244.38 1618.18,1246.01 1621.07,1247.32"/>
        <lane id="eb_c.1778_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1576.25,1227.99 1578.69,1229.43 1582.06,1231.37 1587.16,1234.24 1592.30,1237.04 1597.47,1239.77 1602.67,1242.43 1607.92,1245.03 1613.19,1247.55 1616.72,1249.19 1619.62,1250.50"/>
        <lane id="eb_c.1778_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1574.47,1231.00 1576.93,1232.45 1580.34,1234.41 1585.46,1237.30 1590.64,1240.12 1595.85,1242.87 1601.09,1245.55 1606.38,1248.17 1611.69,1250.71 1615.26,1252.37 1618.18,1253.69"/>
        <lane id="eb_c.1778_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1572.69,1234.02 1575.17,1235.48 1578.61,1237.45 1583.77,1240.36 1588.99,1243.21 1594.24,1245.98 1599.52,1248.68 1604.85,1251.32 1610.20,1253.88 1613.80,1255.55 1616.74,1256.88"/>
    </edge>
    <edge id="eb_c.1827" from="eb_c.1827" to="eb_c.1877" priority="10" spreadType="center" shape="1619.04,1252.16 1621.34,1253.19 1624.93,1254.76 1630.33,1257.05 1635.77,1259.28 1641.23,1261.43 1646.72,1263.50 1652.24,1265.51 1657.78,1267.44 1661.49,1268.68 1665.11,1269.86">
        <lane id="eb_c.1827_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1621.32,1247.43 1623.46,1248.39 1627.00,1249.94 1632.35,1252.20 1637.73,1254.41 1643.12,1256.53 1648.54,1258.58 1654.00,1260.56 1659.48,1262.47 1663.14,1263.69 1666.60,1264.82"/>
        <lane id="eb_c.1827_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1619.89,1250.62 1622.05,1251.59 1625.62,1253.15 1631.00,1255.43 1636.42,1257.66 1641.86,1259.80 1647.33,1261.86 1652.83,1263.86 1658.35,1265.78 1662.04,1267.02 1665.51,1268.15"/>
        <lane id="eb_c.1827_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1618.46,1253.82 1620.63,1254.79 1624.24,1256.37 1629.66,1258.67 1635.12,1260.90 1640.60,1263.06 1646.11,1265.14 1651.65,1267.16 1657.21,1269.10 1660.94,1270.34 1664.43,1271.48"/>
        <lane id="eb_c.1827_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1617.03,1257.01 1619.22,1257.99 1622.86,1259.58 1628.31,1261.90 1633.81,1264.15 1639.34,1266.33 1644.90,1268.42 1650.48,1270.46 1656.08,1272.41 1659.84,1273.67 1663.34,1274.81"/>
    </edge>
    <edge id="eb_c.1877" from="eb_c.1877" to="eb_c.1926" priority="10" spreadType="center" shape="1665.11,1269.86 1670.81,1271.65 1676.44,1273.34 1680.20,1274.42 1683.97,1275.46 1689.65,1276.97 1695.34,1278.40 1701.05,1279.76 1706.78,1281.03 1710.61,1281.84 1712.88,1282.31">
        <lane id="eb_c.1877_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1666.82,1264.90 1672.35,1266.63 1677.93,1268.30 1681.62,1269.37 1685.34,1270.39 1690.96,1271.89 1696.59,1273.30 1702.23,1274.64 1707.90,1275.90 1711.69,1276.70 1713.80,1277.14"/>
        <lane id="eb_c.1877_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1665.77,1268.23 1671.32,1269.98 1676.94,1271.66 1680.67,1272.74 1684.43,1273.77 1690.09,1275.28 1695.76,1276.70 1701.44,1278.05 1707.15,1279.32 1710.97,1280.13 1713.09,1280.57"/>
        <lane id="eb_c.1877_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1664.73,1271.57 1670.30,1273.32 1675.94,1275.02 1679.73,1276.10 1683.51,1277.15 1689.21,1278.66 1694.92,1280.10 1700.66,1281.47 1706.41,1282.74 1710.25,1283.55 1712.38,1283.99"/>
        <lane id="eb_c.1877_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1663.68,1274.91 1669.27,1276.67 1674.95,1278.38 1678.78,1279.47 1682.60,1280.53 1688.34,1282.05 1694.09,1283.50 1699.87,1284.88 1705.66,1286.16 1709.53,1286.98 1711.67,1287.42"/>
    </edge>
    <edge id="eb_c.1926" from="eb_c.1926" to="eb_c.1975" priority="10" spreadType="center" shape="1712.88,1282.31 1716.37,1283.00 1720.21,1283.72 1725.99,1284.75 1731.79,1285.69 1737.59,1286.56 1743.41,1287.35 1749.24,1288.07 1755.07,1288.70 1758.97,1289.09 1761.73,1289.34">
        <lane id="eb_c.1926_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1714.04,1277.19 1717.36,1277.84 1721.15,1278.55 1726.87,1279.57 1732.60,1280.50 1738.33,1281.36 1744.08,1282.14 1749.84,1282.85 1755.62,1283.48 1759.47,1283.86 1762.06,1284.10"/>
        <lane id="eb_c.1926_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1713.36,1280.62 1716.70,1281.28 1720.52,1282.00 1726.28,1283.02 1732.06,1283.96 1737.84,1284.83 1743.63,1285.61 1749.44,1286.33 1755.25,1286.96 1759.14,1287.35 1761.74,1287.58"/>
        <lane id="eb_c.1926_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1712.69,1284.06 1716.04,1284.72 1719.90,1285.44 1725.70,1286.48 1731.52,1287.42 1737.34,1288.29 1743.19,1289.09 1749.04,1289.81 1754.89,1290.44 1758.80,1290.83 1761.42,1291.07"/>
        <lane id="eb_c.1926_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1712.01,1287.49 1715.38,1288.16 1719.27,1288.89 1725.11,1289.93 1730.98,1290.88 1736.85,1291.76 1742.74,1292.56 1748.64,1293.29 1754.52,1293.92 1758.47,1294.32 1761.11,1294.56"/>
    </edge>
    <edge id="eb_c.1975" from="eb_c.1975" to="eb_c.2025" priority="10" spreadType="center" shape="1761.73,1289.34 1766.76,1289.75 1772.62,1290.15 1778.48,1290.47 1784.35,1290.72 1790.22,1290.89 1796.09,1290.98 1800.00,1291.00 1811.07,1291.00">
        <lane id="eb_c.1975_0" index="0" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1762.30,1284.12 1767.15,1284.51 1772.94,1284.91 1778.73,1285.23 1784.54,1285.47 1790.34,1285.64 1796.15,1285.73 1800.01,1285.75 1811.07,1285.75"/>
        <lane id="eb_c.1975_1" index="1" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1762.02,1287.61 1766.89,1288.00 1772.73,1288.40 1778.56,1288.72 1784.41,1288.97 1790.26,1289.14 1796.11,1289.23 1800.00,1289.25 1811.07,1289.25"/>
        <lane id="eb_c.1975_2" index="2" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1761.74,1291.10 1766.63,1291.50 1772.51,1291.90 1778.40,1292.22 1784.29,1292.47 1790.18,1292.64 1796.07,1292.73 1800.00,1292.75 1811.07,1292.75"/>
        <lane id="eb_c.1975_3" index="3" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1761.45,1294.58 1766.37,1294.99 1772.30,1295.39 1778.23,1295.71 1784.16,1295.97 1790.10,1296.14 1796.03,1296.23 1799.99,1296.25 1811.07,1296.25"/>
    </edge>
    <edge id="eb_c.198" from="eb_c.198" to="eb_c.247" priority="10" spreadType="center" shape="897.54,-9.00 904.07,-8.98 910.18,-8.89 916.29,-8.71 922.40,-8.45 928.50,-8.12 934.59,-7.69 940.68,-7.19 946.84,-6.60">
        <lane id="eb_c.198_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="897.71,-14.25 904.12,-14.23 910.30,-14.14 916.48,-13.96 922.65,-13.69 928.83,-13.36 934.99,-12.92 941.15,-12.42 947.19,-11.84"/>
        <lane id="eb_c.198_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="897.70,-10.75 904.09,-10.73 910.22,-10.64 916.35,-10.46 922.48,-10.20 928.61,-9.87 934.72,-9.43 940.84,-8.93 946.86,-8.36"/>
        <lane id="eb_c.198_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="897.68,-7.25 904.05,-7.23 910.14,-7.14 916.23,-6.96 922.32,-6.70 928.39,-6.37 934.46,-5.95 940.52,-5.45 946.53,-4.87"/>
        <lane id="eb_c.198_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="897.67,-3.75 904.02,-3.73 910.06,-3.64 916.10,-3.46 922.15,-3.21 928.17,-2.88 934.19,-2.46 940.21,-1.96 946.19,-1.39"/>
    </edge>
    <edge id="eb_c.2025" from="eb_c.2025" to="eb_c.2074" priority="10" spreadType="center">
        <lane id="eb_c.2025_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1811.07,1285.75 1860.46,1285.75"/>
        <lane id="eb_c.2025_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1811.07,1289.25 1860.46,1289.25"/>
        <lane id="eb_c.2025_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1811.07,1292.75 1860.46,1292.75"/>
        <lane id="eb_c.2025_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1811.07,1296.25 1860.46,1296.25"/>
    </edge>
    <edge id="eb_c.2074" from="eb_c.2074" to="eb_c.2124" priority="10" spreadType="center">
        <lane id="eb_c.2074_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1860.46,1285.75 1909.84,1285.75"/>
        <lane id="eb_c.2074_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1860.46,1289.25 1909.84,1289.25"/>
        <lane id="eb_c.2074_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1860.46,1292.75 1909.84,1292.75"/>
        <lane id="eb_c.2074_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1860.46,1296.25 1909.84,1296.25"/>
    </edge>
    <edge id="eb_c.2124" from="eb_c.2124" to="eb_c.2173" priority="10" spreadType="center">
        <lane id="eb_c.2124_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1909.84,1285.75 1959.22,1285.75"/>
        <lane id="eb_c.2124_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1909.84,1289.25 1959.22,1289.25"/>
        <lane id="eb_c.2124_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1909.84,1292.75 1959.22,1292.75"/>
        <lane id="eb_c.2124_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1909.84,1296.25 1959.22,1296.25"/>
    </edge>
    <edge id="eb_c.2173" from="eb_c.2173" to="eb_c.2222" priority="10" spreadType="center">
        <lane id="eb_c.2173_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1959.22,1285.75 2008.61,1285.75"/>
        <lane id="eb_c.2173_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1959.22,1289.25 2008.61,1289.25"/>
        <lane id="eb_c.2173_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1959.22,1292.75 2008.61,1292.75"/>
        <lane id="eb_c.2173_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1959.22,1296.25 2008.61,1296.25"/>
    </edge>
    <edge id="eb_c.2222" from="eb_c.2222" to="eb_c.2272" priority="10" spreadType="center">
        <lane id="eb_c.2222_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2008.61,1285.75 2058.00,1285.75"/>
        <lane id="eb_c.2222_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2008.61,1289.25 2058.00,1289.25"/>
        <lane id="eb_c.2222_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2008.61,1292.75 2058.00,1292.75"/>
        <lane id="eb_c.2222_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2008.61,1296.25 2058.00,1296.25"/>
    </edge>
    <edge id="eb_c.2272" from="eb_c.2272" to="eb_c.2321" priority="10" spreadType="center">
        <lane id="eb_c.2272_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2058.00,1285.75 2107.38,1285.75"/>
        <lane id="eb_c.2272_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2058.00,1289.25 2107.38,1289.25"/>
        <lane id="eb_c.2272_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2058.00,1292.75 2107.38,1292.75"/>
        <lane id="eb_c.2272_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2058.00,1296.25 2107.38,1296.25"/>
    </edge>
    <edge id="eb_c.2321" from="eb_c.2321" to="eb_c.2370" priority="10" spreadType="center">
        <lane id="eb_c.2321_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2107.38,1285.75 2156.76,1285.75"/>
        <lane id="eb_c.2321_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2107.38,1289.25 2156.76,1289.25"/>
        <lane id="eb_c.2321_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2107.38,1292.75 2156.76,1292.75"/>
        <lane id="eb_c.2321_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2107.38,1296.25 2156.76,1296.25"/>
    </edge>
    <edge id="eb_c.2370" from="eb_c.2370" to="eb_c.2420" priority="10" spreadType="center">
        <lane id="eb_c.2370_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2156.76,1285.75 2206.15,1285.75"/>
        <lane id="eb_c.2370_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2156.76,1289.25 2206.15,1289.25"/>
        <lane id="eb_c.2370_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2156.76,1292.75 2206.15,1292.75"/>
        <lane id="eb_c.2370_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2156.76,1296.25 2206.15,1296.25"/>
    </edge>
    <edge id="eb_c.2420" from="eb_c.2420" to="eb_c.2469" priority="10" spreadType="center">
        <lane id="eb_c.2420_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2206.15,1285.75 2255.54,1285.75"/>
        <lane id="eb_c.2420_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2206.15,1289.25 2255.54,1289.25"/>
        <lane id="eb_c.2420_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2206.15,1292.75 2255.54,1292.75"/>
        <lane id="eb_c.2420_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2206.15,1296.25 2255.54,1296.25"/>
    </edge>
    <edge id="eb_c.2469" from="eb_c.2469" to="eb_c.2519" priority="10" spreadType="center">
        <lane id="eb_c.2469_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2255.54,1285.75 2304.92,1285.75"/>
        <lane id="eb_c.2469_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2255.54,1289.25 2304.92,1289.25"/>
        <lane id="eb_c.2469_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2255.54,1292.75 2304.92,1292.75"/>
        <lane id="eb_c.2469_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2255.54,1296.25 2304.92,1296.25"/>
    </edge>
    <edge id="eb_c.247" from="eb_c.247" to="eb_c.296" priority="10" spreadType="center" shape="946.84,-6.60 952.84,-5.95 958.90,-5.20 964.96,-4.38 971.00,-3.48 977.03,-2.49 983.04,-1.42 989.05,-0.28 993.04,0.53 995.60,1.07">
        <lane id="eb_c.247_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="947.55,-11.80 953.45,-11.16 959.57,-10.41 965.70,-9.58 971.81,-8.67 977.92,-7.66 983.99,-6.58 990.05,-5.43 994.10,-4.61 996.54,-4.10"/>
        <lane id="eb_c.247_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="947.17,-8.32 953.04,-7.69 959.12,-6.94 965.21,-6.11 971.27,-5.21 977.33,-4.21 983.36,-3.14 989.38,-2.00 993.39,-1.18 995.82,-0.67"/>
        <lane id="eb_c.247_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="946.80,-4.84 952.64,-4.21 958.68,-3.46 964.71,-2.65 970.73,-1.75 976.73,-0.77 982.72,0.30 988.72,1.44 992.69,2.24 995.09,2.75"/>
        <lane id="eb_c.247_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="946.42,-1.36 952.23,-0.74 958.23,0.01 964.22,0.82 970.19,1.71 976.14,2.68 982.09,3.74 988.05,4.87 991.98,5.67 994.37,6.18"/>
    </edge>
    <edge id="eb_c.2519" from="eb_c.2519" to="eb_c.2568" priority="10" spreadType="center">
        <lane id="eb_c.2519_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2304.92,1285.75 2354.30,1285.75"/>
        <lane id="eb_c.2519_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2304.92,1289.25 2354.30,1289.25"/>
        <lane id="eb_c.2519_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2304.92,1292.75 2354.30,1292.75"/>
        <lane id="eb_c.2519_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2304.92,1296.25 2354.30,1296.25"/>
    </edge>
    <edge id="eb_c.2568" from="eb_c.2568" to="eb_c.2617" priority="10" spreadType="center">
        <lane id="eb_c.2568_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2354.30,1285.75 2403.69,1285.75"/>
        <lane id="eb_c.2568_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2354.30,1289.25 2403.69,1289.25"/>
        <lane id="eb_c.2568_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2354.30,1292.75 2403.69,1292.75"/>
        <lane id="eb_c.2568_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2354.30,1296.25 2403.69,1296.25"/>
    </edge>
    <edge id="eb_c.2617" from="eb_c.2617" to="eb_c.2667" priority="10" spreadType="center">
        <lane id="eb_c.2617_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2403.69,1285.75 2453.07,1285.75"/>
        <lane id="eb_c.2617_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2403.69,1289.25 2453.07,1289.25"/>
        <lane id="eb_c.2617_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2403.69,1292.75 2453.07,1292.75"/>
        <lane id="eb_c.2617_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2403.69,1296.25 2453.07,1296.25"/>
    </edge>
    <edge id="eb_c.2667" from="eb_c.2667" to="eb_c.2716" priority="10" spreadType="center">
        <lane id="eb_c.2667_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2453.07,1285.75 2502.46,1285.75"/>
        <lane id="eb_c.2667_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2453.07,1289.25 2502.46,1289.25"/>
        <lane id="eb_c.2667_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2453.07,1292.75 2502.46,1292.75"/>
        <lane id="eb_c.2667_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2453.07,1296.25 2502.46,1296.25"/>
    </edge>
    <edge id="eb_c.2716" from="eb_c.2716" to="eb_c.2766" priority="10" spreadType="center">
        <lane id="eb_c.2716_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2502.46,1285.75 2551.84,1285.75"/>
        <lane id="eb_c.2716_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2502.46,1289.25 2551.84,1289.25"/>
        <lane id="eb_c.2716_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2502.46,1292.75 2551.84,1292.75"/>
        <lane id="eb_c.2716_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2502.46,1296.25 2551.84,1296.25"/>
    </edge>
    <edge id="eb_c.2766" from="eb_c.2766" to="eb_c.2815" priority="10" spreadType="center">
        <lane id="eb_c.2766_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2551.84,1285.75 2601.23,1285.75"/>
        <lane id="eb_c.2766_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2551.84,1289.25 2601.23,1289.25"/>
        <lane id="eb_c.2766_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2551.84,1292.75 2601.23,1292.75"/>
        <lane id="eb_c.2766_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2551.84,1296.25 2601.23,1296.25"/>
    </edge>
    <edge id="eb_c.2815" from="eb_c.2815" to="eb_c.2864" priority="10" spreadType="center">
        <lane id="eb_c.2815_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2601.23,1285.75 2650.62,1285.75"/>
        <lane id="eb_c.2815_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2601.23,1289.25 2650.62,1289.25"/>
        <lane id="eb_c.2815_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2601.23,1292.75 2650.62,1292.75"/>
        <lane id="eb_c.2815_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2601.23,1296.25 2650.62,1296.25"/>
    </edge>
    <edge id="eb_c.2864" from="eb_c.2864" to="eb1" priority="10" spreadType="center">
        <lane id="eb_c.2864_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2650.62,1285.75 2700.00,1285.75"/>
        <lane id="eb_c.2864_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2650.62,1289.25 2700.00,1289.25"/>
        <lane id="eb_c.2864_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2650.62,1292.75 2700.00,1292.75"/>
        <lane id="eb_c.2864_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="2650.62,1296.25 2700.00,1296.25"/>
    </edge>
    <edge id="eb_c.296" from="eb_c.296" to="eb_c.346" priority="10" spreadType="center" shape="995.60,1.07 1001.00,2.25 1006.95,3.64 1012.89,5.10 1018.80,6.64 1024.69,8.26 1030.56,9.96 1036.40,11.74 1040.29,12.96 1043.26,13.93">
        <lane id="eb_c.296_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="996.87,-4.03 1002.16,-2.87 1008.17,-1.47 1014.18,0.01 1020.16,1.57 1026.12,3.21 1032.06,4.93 1037.95,6.72 1041.89,7.96 1044.75,8.89"/>
        <lane id="eb_c.296_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="996.12,-0.61 1001.39,0.54 1007.36,1.94 1013.32,3.40 1019.25,4.95 1025.17,6.58 1031.06,8.28 1036.92,10.07 1040.82,11.29 1043.66,12.22"/>
        <lane id="eb_c.296_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="995.37,2.81 1000.61,3.96 1006.54,5.34 1012.46,6.80 1018.35,8.33 1024.21,9.94 1030.06,11.64 1035.88,13.41 1039.76,14.63 1042.57,15.55"/>
        <lane id="eb_c.296_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="994.62,6.23 999.84,7.37 1005.73,8.75 1011.60,10.19 1017.44,11.71 1023.26,13.31 1029.06,14.99 1034.85,16.76 1038.69,17.96 1041.49,18.87"/>
    </edge>
    <edge id="eb_c.346" from="eb_c.346" to="eb_c.395" priority="10" spreadType="center" shape="1043.26,13.93 1046.09,14.87 1049.95,16.18 1055.71,18.22 1061.44,20.33 1067.15,22.52 1072.82,24.78 1078.47,27.12 1084.08,29.53 1089.26,31.84">
        <lane id="eb_c.346_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1045.06,8.99 1047.76,9.89 1051.68,11.22 1057.49,13.28 1063.29,15.42 1069.06,17.63 1074.80,19.92 1080.51,22.28 1086.18,24.72 1091.26,26.98"/>
        <lane id="eb_c.346_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1043.95,12.32 1046.65,13.21 1050.53,14.53 1056.30,16.57 1062.06,18.69 1067.79,20.89 1073.48,23.16 1079.15,25.51 1084.78,27.93 1089.84,30.18"/>
        <lane id="eb_c.346_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1042.85,15.64 1045.53,16.53 1049.37,17.83 1055.12,19.87 1060.82,21.97 1066.51,24.15 1072.16,26.40 1077.79,28.73 1083.38,31.13 1088.41,33.38"/>
        <lane id="eb_c.346_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1041.75,18.96 1044.42,19.85 1048.22,21.14 1053.93,23.16 1059.59,25.24 1065.24,27.41 1070.84,29.64 1076.43,31.96 1081.98,34.34 1086.99,36.57"/>
    </edge>
    <edge id="eb_c.395" from="eb_c.395" to="eb_c.444" priority="10" spreadType="center" shape="1089.26,31.84 1091.52,32.86 1095.21,34.58 1100.72,37.22 1106.20,39.92 1111.64,42.70 1117.04,45.56 1122.41,48.48 1127.73,51.48 1133.07,54.58">
        <lane id="eb_c.395_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1091.56,27.12 1093.72,28.09 1097.46,29.84 1103.01,32.50 1108.55,35.23 1114.06,38.04 1119.52,40.93 1124.95,43.89 1130.34,46.92 1135.58,49.97"/>
        <lane id="eb_c.395_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1090.12,30.31 1092.25,31.27 1095.96,33.00 1101.48,35.65 1106.98,38.36 1112.45,41.15 1117.87,44.02 1123.26,46.95 1128.60,49.96 1133.82,52.99"/>
        <lane id="eb_c.395_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1088.68,33.50 1090.79,34.45 1094.46,36.16 1099.96,38.79 1105.42,41.48 1110.83,44.25 1116.21,47.10 1121.56,50.01 1126.86,53.00 1132.06,56.02"/>
        <lane id="eb_c.395_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1087.24,36.69 1089.32,37.63 1092.96,39.32 1098.43,41.94 1103.85,44.61 1109.22,47.36 1114.56,50.19 1119.87,53.07 1125.12,56.04 1130.31,59.05"/>
    </edge>
    <edge id="eb_c.444" from="eb_c.444" to="eb_c.494" priority="10" spreadType="center" shape="1133.07,54.58 1138.26,57.68 1143.46,60.89 1148.62,64.16 1153.73,67.51 1158.80,70.92 1163.83,74.40 1168.80,77.94 1172.10,80.34 1174.18,81.89">
        <lane id="eb_c.444_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1135.89,50.15 1140.99,53.19 1146.24,56.44 1151.46,59.75 1156.63,63.14 1161.76,66.58 1166.85,70.10 1171.86,73.68 1175.21,76.11 1177.20,77.59"/>
        <lane id="eb_c.444_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1134.09,53.15 1139.17,56.18 1144.39,59.41 1149.57,62.69 1154.70,66.05 1159.79,69.47 1164.84,72.97 1169.82,76.52 1173.14,78.93 1175.11,80.40"/>
        <lane id="eb_c.444_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1132.30,56.16 1137.35,59.18 1142.53,62.37 1147.67,65.63 1152.76,68.97 1157.81,72.37 1162.82,75.83 1167.78,79.36 1171.06,81.75 1173.01,83.20"/>
        <lane id="eb_c.444_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1130.50,59.16 1135.53,62.17 1140.68,65.34 1145.78,68.57 1150.83,71.88 1155.84,75.26 1160.81,78.70 1165.74,82.20 1168.99,84.57 1170.92,86.01"/>
    </edge>
    <edge id="eb_c.49" from="eb_c.49" to="eb_c.99" priority="10" spreadType="center">
        <lane id="eb_c.49_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="749.38,-14.25 798.77,-14.25"/>
        <lane id="eb_c.49_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="749.38,-10.75 798.77,-10.75"/>
        <lane id="eb_c.49_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="749.38,-7.25 798.77,-7.25"/>
        <lane id="eb_c.49_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="749.38,-3.75 798.77,-3.75"/>
    </edge>
    <edge id="eb_c.494" from="eb_c.494" to="eb_c.543" priority="10" spreadType="center" shape="1174.18,81.89 1178.61,85.23 1183.44,88.97 1188.22,92.78 1192.95,96.65 1197.63,100.58 1202.26,104.57 1206.83,108.62 1209.85,111.36 1212.13,113.46">
        <lane id="eb_c.494_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1177.46,77.79 1181.80,81.06 1186.68,84.84 1191.52,88.70 1196.30,92.61 1201.03,96.58 1205.71,100.62 1210.33,104.71 1213.39,107.48 1215.58,109.50"/>
        <lane id="eb_c.494_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1175.35,80.58 1179.67,83.84 1184.52,87.59 1189.32,91.42 1194.07,95.30 1198.76,99.25 1203.41,103.25 1208.00,107.32 1211.03,110.07 1213.21,112.07"/>
        <lane id="eb_c.494_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1173.25,83.38 1177.55,86.62 1182.36,90.35 1187.12,94.14 1191.83,98.00 1196.50,101.91 1201.11,105.89 1205.66,109.92 1208.67,112.65 1210.84,114.65"/>
        <lane id="eb_c.494_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1171.14,86.17 1175.42,89.40 1180.20,93.10 1184.92,96.86 1189.60,100.69 1194.23,104.58 1198.81,108.52 1203.33,112.53 1206.31,115.24 1208.46,117.22"/>
    </edge>
    <edge id="eb_c.543" from="eb_c.543" to="eb_c.593" priority="10" spreadType="center" shape="1212.13,113.46 1214.33,115.52 1217.28,118.32 1221.67,122.57 1226.00,126.88 1230.27,131.25 1234.48,135.67 1238.64,140.15 1242.73,144.69 1246.46,148.93">
        <lane id="eb_c.543_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1215.83,109.73 1217.93,111.70 1220.92,114.53 1225.35,118.82 1229.73,123.18 1234.05,127.60 1238.30,132.07 1242.51,136.61 1246.65,141.20 1250.30,145.35"/>
        <lane id="eb_c.543_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1213.43,112.28 1215.53,114.25 1218.49,117.06 1222.90,121.32 1227.24,125.65 1231.53,130.03 1235.75,134.47 1239.93,138.97 1244.04,143.53 1247.68,147.66"/>
        <lane id="eb_c.543_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1211.04,114.84 1213.13,116.79 1216.07,119.58 1220.44,123.82 1224.76,128.11 1229.01,132.47 1233.21,136.87 1237.35,141.33 1241.42,145.85 1245.05,149.97"/>
        <lane id="eb_c.543_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1208.65,117.39 1210.73,119.34 1213.64,122.11 1217.99,126.32 1222.27,130.58 1226.49,134.90 1230.66,139.27 1234.77,143.69 1238.81,148.18 1242.42,152.29"/>
    </edge>
    <edge id="eb_c.593" from="eb_c.593" to="eb_c.642" priority="10" spreadType="center" shape="1246.46,148.93 1248.10,150.82 1250.74,153.92 1254.65,158.62 1258.50,163.36 1262.28,168.16 1266.00,173.01 1269.66,177.90 1273.24,182.85 1276.79,187.87">
        <lane id="eb_c.593_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1250.52,145.60 1252.08,147.40 1254.76,150.54 1258.71,155.29 1262.60,160.08 1266.43,164.94 1270.18,169.84 1273.89,174.79 1277.51,179.80 1280.99,184.72"/>
        <lane id="eb_c.593_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1247.88,147.90 1249.43,149.68 1252.08,152.79 1256.00,157.51 1259.87,162.27 1263.66,167.09 1267.39,171.95 1271.07,176.86 1274.66,181.83 1278.14,186.74"/>
        <lane id="eb_c.593_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1245.24,150.19 1246.77,151.96 1249.40,155.05 1253.30,159.73 1257.13,164.45 1260.90,169.23 1264.61,174.07 1268.25,178.94 1271.82,183.87 1275.28,188.76"/>
        <lane id="eb_c.593_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1242.59,152.48 1244.12,154.24 1246.72,157.30 1250.59,161.95 1254.40,166.64 1258.13,171.38 1261.82,176.18 1265.43,181.01 1268.97,185.90 1272.42,190.78"/>
    </edge>
    <edge id="eb_c.642" from="eb_c.642" to="eb_c.691" priority="10" spreadType="center" shape="1276.79,187.87 1280.22,192.88 1283.61,197.96 1286.93,203.09 1290.19,208.27 1293.37,213.48 1296.48,218.74 1299.53,224.04 1301.52,227.59 1302.76,229.85">
        <lane id="eb_c.642_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1281.20,185.02 1284.57,189.94 1288.00,195.08 1291.36,200.27 1294.65,205.50 1297.87,210.78 1301.01,216.09 1304.09,221.44 1306.11,225.04 1307.29,227.19"/>
        <lane id="eb_c.642_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1278.32,187.00 1281.67,191.90 1285.07,197.00 1288.41,202.15 1291.68,207.35 1294.87,212.58 1297.99,217.86 1301.05,223.17 1303.05,226.74 1304.22,228.88"/>
        <lane id="eb_c.642_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1275.43,188.98 1278.77,193.86 1282.15,198.92 1285.45,204.03 1288.70,209.19 1291.87,214.38 1294.97,219.62 1298.01,224.91 1299.99,228.44 1301.15,230.56"/>
        <lane id="eb_c.642_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1272.54,190.95 1275.87,195.82 1279.22,200.84 1282.50,205.91 1285.73,211.04 1288.87,216.18 1291.95,221.39 1294.97,226.64 1296.93,230.14 1298.09,232.24"/>
    </edge>
    <edge id="eb_c.691" from="eb_c.691" to="eb_c.741" priority="10" spreadType="center" shape="1302.76,229.85 1305.40,234.75 1308.23,240.17 1310.99,245.62 1313.67,251.11 1316.28,256.63 1318.82,262.19 1321.28,267.78 1322.88,271.53 1324.07,274.38">
        <lane id="eb_c.691_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1307.45,227.49 1310.04,232.29 1312.90,237.77 1315.69,243.28 1318.40,248.84 1321.04,254.42 1323.61,260.04 1326.09,265.69 1327.72,269.49 1328.86,272.22"/>
        <lane id="eb_c.691_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1304.37,229.15 1306.95,233.93 1309.79,239.37 1312.56,244.84 1315.25,250.35 1317.87,255.89 1320.42,261.47 1322.88,267.08 1324.49,270.85 1325.63,273.57"/>
        <lane id="eb_c.691_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1301.29,230.81 1303.85,235.57 1306.67,240.97 1309.42,246.40 1312.09,251.87 1314.69,257.37 1317.22,262.91 1319.68,268.48 1321.27,272.21 1322.40,274.92"/>
        <lane id="eb_c.691_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1298.21,232.47 1300.76,237.21 1303.56,242.57 1306.29,247.96 1308.94,253.38 1311.52,258.84 1314.03,264.34 1316.47,269.87 1318.04,273.57 1319.17,276.27"/>
    </edge>
    <edge id="eb_c.741" from="eb_c.741" to="eb_c.790" priority="10" spreadType="center" shape="1324.07,274.38 1325.22,277.18 1326.74,280.96 1328.95,286.65 1331.09,292.38 1333.15,298.13 1335.13,303.91 1337.04,309.71 1338.86,315.54 1340.48,320.93">
        <lane id="eb_c.741_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1328.98,272.52 1330.08,275.21 1331.62,279.04 1333.86,284.78 1336.02,290.58 1338.10,296.39 1340.11,302.24 1342.04,308.11 1343.88,314.00 1345.47,319.28"/>
        <lane id="eb_c.741_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1325.75,273.85 1326.84,276.52 1328.37,280.32 1330.59,286.03 1332.73,291.78 1334.80,297.55 1336.79,303.35 1338.71,309.18 1340.53,315.03 1342.11,320.29"/>
        <lane id="eb_c.741_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1322.51,275.18 1323.60,277.84 1325.11,281.60 1327.31,287.27 1329.45,292.98 1331.50,298.71 1333.47,304.47 1335.37,310.24 1337.19,316.05 1338.76,321.29"/>
        <lane id="eb_c.741_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1319.27,276.51 1320.36,279.15 1321.86,282.88 1324.04,288.52 1326.16,294.18 1328.20,299.87 1330.15,305.58 1332.04,311.31 1333.84,317.08 1335.41,322.30"/>
    </edge>
    <edge id="eb_c.790" from="eb_c.790" to="eb_c.840" priority="10" spreadType="center" shape="1340.48,320.93 1341.18,323.35 1342.29,327.27 1343.88,333.17 1345.40,339.09 1346.84,345.03 1348.19,350.99 1349.47,356.96 1350.67,362.95 1351.79,368.98">
        <lane id="eb_c.790_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1345.56,319.61 1346.23,321.91 1347.35,325.88 1348.96,331.83 1350.49,337.82 1351.95,343.83 1353.32,349.86 1354.61,355.89 1355.82,361.96 1356.92,367.88"/>
        <lane id="eb_c.790_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1342.20,320.59 1342.86,322.87 1343.98,326.81 1345.57,332.72 1347.10,338.67 1348.54,344.63 1349.90,350.61 1351.18,356.60 1352.39,362.62 1353.48,368.52"/>
        <lane id="eb_c.790_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1338.84,321.56 1339.50,323.83 1340.60,327.73 1342.19,333.62 1343.70,339.51 1345.14,345.43 1346.48,351.37 1347.76,357.32 1348.95,363.28 1350.04,369.16"/>
        <lane id="eb_c.790_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1335.48,322.53 1336.13,324.79 1337.23,328.66 1338.80,334.51 1340.31,340.36 1341.73,346.23 1343.06,352.12 1344.33,358.03 1345.52,363.94 1346.60,369.79"/>
    </edge>
    <edge id="eb_c.840" from="eb_c.840" to="eb_c.889" priority="10" spreadType="center" shape="1351.79,368.98 1352.83,374.98 1353.79,381.01 1354.66,387.06 1355.46,393.12 1356.18,399.19 1356.81,405.26 1357.37,411.35 1357.70,415.41 1357.88,417.96">
        <lane id="eb_c.840_0" index="0" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1356.99,368.23 1358.01,374.12 1358.98,380.22 1359.86,386.34 1360.67,392.47 1361.40,398.61 1362.04,404.75 1362.60,410.89 1362.93,415.01 1363.11,417.44"/>
        <lane id="eb_c.840_1" index="1" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1353.54,368.83 1354.56,374.69 1355.52,380.75 1356.39,386.82 1357.20,392.90 1357.92,399.00 1358.55,405.09 1359.11,411.20 1359.44,415.28 1359.62,417.69"/>
        <lane id="eb_c.840_2" index="2" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1350.09,369.42 1351.10,375.27 1352.06,381.27 1352.93,387.30 1353.72,393.34 1354.44,399.38 1355.07,405.43 1355.63,411.50 1355.96,415.54 1356.12,417.93"/>
        <lane id="eb_c.840_3" index="3" allow="passenger" speed="27.78" length="49.08" width="3.50" shape="1346.64,370.02 1347.65,375.84 1348.60,381.80 1349.46,387.78 1350.25,393.77 1350.96,399.77 1351.58,405.77 1352.14,411.81 1352.47,415.81 1352.63,418.18"/>
    </edge>
    <edge id="eb_c.889" from="eb_c.889" to="eb_c.938" priority="10" spreadType="center" shape="1357.88,417.96 1358.24,423.54 1358.55,429.64 1358.71,433.71 1358.89,439.82 1358.96,443.89 1359.00,447.96 1359.00,467.32">
        <lane id="eb_c.889_0" index="0" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1363.13,417.77 1363.48,423.24 1363.79,429.40 1363.96,433.53 1364.14,439.69 1364.21,443.82 1364.25,447.93 1364.25,467.32"/>
        <lane id="eb_c.889_1" index="1" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1359.64,418.00 1359.99,423.44 1360.30,429.56 1360.46,433.65 1360.64,439.78 1360.71,443.87 1360.75,447.95 1360.75,467.32"/>
        <lane id="eb_c.889_2" index="2" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1356.14,418.22 1356.49,423.64 1356.80,429.72 1356.96,433.77 1357.14,439.86 1357.21,443.91 1357.25,447.97 1357.25,467.32"/>
        <lane id="eb_c.889_3" index="3" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1352.65,418.45 1353.00,423.84 1353.31,429.88 1353.46,433.89 1353.64,439.95 1353.71,443.96 1353.75,447.99 1353.75,467.32"/>
    </edge>
    <edge id="eb_c.938" from="eb_c.938" to="eb_c.988" priority="10" spreadType="center">
        <lane id="eb_c.938_0" index="0" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1364.25,467.32 1364.25,516.70"/>
        <lane id="eb_c.938_1" index="1" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1360.75,467.32 1360.75,516.70"/>
        <lane id="eb_c.938_2" index="2" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1357.25,467.32 1357.25,516.70"/>
        <lane id="eb_c.938_3" index="3" allow="passenger" speed="27.78" length="49.38" width="3.50" shape="1353.75,467.32 1353.75,516.70"/>
    </edge>
    <edge id="eb_c.988" from="eb_c.988" to="eb_c.1037" priority="10" spreadType="center">
        <lane id="eb_c.988_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1364.25,516.70 1364.25,566.09"/>
        <lane id="eb_c.988_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1360.75,516.70 1360.75,566.09"/>
        <lane id="eb_c.988_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1357.25,516.70 1357.25,566.09"/>
        <lane id="eb_c.988_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1353.75,516.70 1353.75,566.09"/>
    </edge>
    <edge id="eb_c.99" from="eb_c.99" to="eb_c.148" priority="10" spreadType="center">
        <lane id="eb_c.99_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="798.77,-14.25 848.16,-14.25"/>
        <lane id="eb_c.99_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="798.77,-10.75 848.16,-10.75"/>
        <lane id="eb_c.99_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="798.77,-7.25 848.16,-7.25"/>
        <lane id="eb_c.99_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="798.77,-3.75 848.16,-3.75"/>
    </edge>
    <edge id="eb_entry" from="s2" to="eb_entry.43" priority="5" spreadType="center" shape="540.00,-70.00 546.96,-69.66 553.91,-68.70 560.87,-67.16 567.83,-65.11 574.78,-62.60 581.74,-59.71">
        <lane id="eb_entry_0" index="0" allow="passenger" speed="16.67" length="31.76" width="3.50" shape="551.37,-69.05 553.91,-68.70 560.87,-67.16 567.83,-65.11 574.78,-62.60 581.64,-59.75"/>
    </edge>
    <edge id="eb_entry.130" from="eb_entry.130" to="eb_on" priority="5" spreadType="center" shape="658.26,-19.29 665.22,-16.40 672.17,-13.89 679.13,-11.84 686.09,-10.30 693.04,-9.34 700.00,-9.00">
        <lane id="eb_entry.130_0" index="0" allow="passenger" speed="16.67" length="0.20" width="3.50" shape="656.26,-20.12 656.45,-20.04"/>
    </edge>
    <edge id="eb_entry.43" from="eb_entry.43" to="eb_entry.87" priority="5" spreadType="center" shape="581.74,-59.71 588.70,-56.49 595.65,-52.99 602.61,-49.29 609.56,-45.43 620.00,-39.50">
        <lane id="eb_entry.43_0" index="0" allow="passenger" speed="16.67" length="43.18" width="3.50" shape="581.84,-59.66 588.70,-56.49 595.65,-52.99 602.61,-49.29 609.56,-45.43 620.00,-39.50"/>
    </edge>
    <edge id="eb_entry.87" from="eb_entry.87" to="eb_entry.130" priority="5" spreadType="center" shape="620.00,-39.50 630.43,-33.57 637.39,-29.71 644.35,-26.01 651.30,-22.51 658.26,-19.29">
        <lane id="eb_entry.87_0" index="0" allow="passenger" speed="16.67" length="43.18" width="3.50" shape="620.00,-39.50 630.43,-33.57 637.39,-29.71 644.35,-26.01 651.30,-22.51 658.16,-19.34"/>
    </edge>
    <edge id="eb_exit" from="eb_off" to="eb_exit.46" priority="5" spreadType="center" shape="250.00,-9.00 257.39,-9.34 264.78,-10.30 272.17,-11.84 279.56,-13.89 286.96,-16.40 294.16,-19.22">
        <lane id="eb_exit_0" index="0" allow="passenger" speed="16.67" length="0.20" width="3.50" shape="295.89,-20.14 296.08,-20.20"/>
    </edge>
    <edge id="eb_exit.137" from="eb_exit.137" to="s1" priority="5" spreadType="center" shape="375.84,-59.78 383.04,-62.60 390.44,-65.11 397.83,-67.16 405.22,-68.70 412.61,-69.66 420.00,-70.00">
        <lane id="eb_exit.137_0" index="0" allow="passenger" speed="16.67" length="34.07" width="3.50" shape="375.95,-59.82 383.04,-62.60 390.44,-65.11 397.83,-67.16 405.22,-68.70 408.62,-69.14"/>
    </edge>
    <edge id="eb_exit.46" from="eb_exit.46" to="eb_exit.91" priority="5" spreadType="center" shape="294.16,-19.22 301.74,-22.51 309.13,-26.01 316.52,-29.71 323.91,-33.57 335.00,-39.50">
        <lane id="eb_exit.46_0" index="0" allow="passenger" speed="16.67" length="45.50" width="3.50" shape="294.27,-19.27 301.74,-22.51 309.13,-26.01 316.52,-29.71 323.91,-33.57 335.00,-39.50"/>
    </edge>
    <edge id="eb_exit.91" from="eb_exit.91" to="eb_exit.137" priority="5" spreadType="center" shape="335.00,-39.50 346.09,-45.43 353.48,-49.29 360.87,-52.99 368.26,-56.49 375.84,-59.78">
        <lane id="eb_exit.91_0" index="0" allow="passenger" speed="16.67" length="45.50" width="3.50" shape="335.00,-39.50 346.09,-45.43 353.48,-49.29 360.87,-52.99 368.26,-56.49 375.73,-59.73"/>
    </edge>
    <edge id="n12" from="n1" to="n12.40" priority="3">
        <lane id="n12_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="2318.50,1371.75 2290.00,1371.75"/>
    </edge>
    <edge id="n12.40" from="n12.40" to="n12.80" priority="3">
        <lane id="n12.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="2290.00,1371.75 2250.00,1371.75"/>
    </edge>
    <edge id="n12.80" from="n12.80" to="n2" priority="3">
        <lane id="n12.80_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="2250.00,1371.75 2221.50,1371.75"/>
    </edge>
    <edge id="n13" from="n1" to="n13.50" priority="3">
        <lane id="n13_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="2331.75,1381.50 2331.75,1420.00"/>
    </edge>
    <edge id="n13.100" from="n13.100" to="n3" priority="3">
        <lane id="n13.100_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="2331.75,1470.00 2331.75,1516.50"/>
    </edge>
    <edge id="n13.50" from="n13.50" to="n13.100" priority="3">
        <lane id="n13.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="2331.75,1420.00 2331.75,1470.00"/>
    </edge>
    <edge id="n24" from="n2" to="n24.50" priority="3">
        <lane id="n24_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="2211.75,1381.50 2211.75,1420.00"/>
    </edge>
    <edge id="n24.100" from="n24.100" to="n4" priority="3">
        <lane id="n24.100_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="2211.75,1470.00 2211.75,1516.50"/>
    </edge>
    <edge id="n24.50" from="n24.50" to="n24.100" priority="3">
        <lane id="n24.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="2211.75,1420.00 2211.75,1470.00"/>
    </edge>
    <edge id="n34" from="n3" to="n34.40" priority="3">
        <lane id="n34_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="2326.50,1521.75 2290.00,1521.75"/>
    </edge>
    <edge id="n34.40" from="n34.40" to="n34.80" priority="3">
        <lane id="n34.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="2290.00,1521.75 2250.00,1521.75"/>
    </edge>
    <edge id="n34.80" from="n34.80" to="n4" priority="3">
        <lane id="n34.80_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="2250.00,1521.75 2213.50,1521.75"/>
    </edge>
    <edge id="s12" from="s1" to="s12.40" priority="3">
        <lane id="s12_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="431.50,-71.75 460.00,-71.75"/>
    </edge>
    <edge id="s12.40" from="s12.40" to="s12.80" priority="3">
        <lane id="s12.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="460.00,-71.75 500.00,-71.75"/>
    </edge>
    <edge id="s12.80" from="s12.80" to="s2" priority="3">
        <lane id="s12.80_0" index="0" allow="passenger" speed="13.89" length="28.50" width="3.50" shape="500.00,-71.75 528.50,-71.75"/>
    </edge>
    <edge id="s13" from="s1" to="s13.50" priority="3">
        <lane id="s13_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="418.25,-81.50 418.25,-120.00"/>
    </edge>
    <edge id="s13.100" from="s13.100" to="s3" priority="3">
        <lane id="s13.100_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="418.25,-170.00 418.25,-216.50"/>
    </edge>
    <edge id="s13.50" from="s13.50" to="s13.100" priority="3">
        <lane id="s13.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="418.25,-120.00 418.25,-170.00"/>
    </edge>
    <edge id="s24" from="s2" to="s24.50" priority="3">
        <lane id="s24_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="538.25,-81.50 538.25,-120.00"/>
    </edge>
    <edge id="s24.100" from="s24.100" to="s4" priority="3">
        <lane id="s24.100_0" index="0" allow="passenger" speed="13.89" length="46.50" width="3.50" shape="538.25,-170.00 538.25,-216.50"/>
    </edge>
    <edge id="s24.50" from="s24.50" to="s24.100" priority="3">
        <lane id="s24.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="538.25,-120.00 538.25,-170.00"/>
    </edge>
    <edge id="s34" from="s3" to="s34.40" priority="3">
        <lane id="s34_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="423.50,-221.75 460.00,-221.75"/>
    </edge>
    <edge id="s34.40" from="s34.40" to="s34.80" priority="3">
        <lane id="s34.40_0" index="0" allow="passenger" speed="13.89" length="40.00" width="3.50" shape="460.00,-221.75 500.00,-221.75"/>
    </edge>
    <edge id="s34.80" from="s34.80" to="s4" priority="3">
        <lane id="s34.80_0" index="0" allow="passenger" speed="13.89" length="36.50" width="3.50" shape="500.00,-221.75 536.50,-221.75"/>
    </edge>
    <edge id="wb_a" from="wb0" to="wb_a.50" priority="10" spreadType="center">
        <lane id="wb_a_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2700.00,1314.25 2650.00,1314.25"/>
        <lane id="wb_a_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2700.00,1310.75 2650.00,1310.75"/>
        <lane id="wb_a_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2700.00,1307.25 2650.00,1307.25"/>
        <lane id="wb_a_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2700.00,1303.75 2650.00,1303.75"/>
    </edge>
    <edge id="wb_a.100" from="wb_a.100" to="wb_a.150" priority="10" spreadType="center">
        <lane id="wb_a.100_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2600.00,1314.25 2550.00,1314.25"/>
        <lane id="wb_a.100_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2600.00,1310.75 2550.00,1310.75"/>
        <lane id="wb_a.100_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2600.00,1307.25 2550.00,1307.25"/>
        <lane id="wb_a.100_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2600.00,1303.75 2550.00,1303.75"/>
    </edge>
    <edge id="wb_a.150" from="wb_a.150" to="wb_off" priority="10" spreadType="center">
        <lane id="wb_a.150_0" index="0" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="2550.00,1314.25 2477.67,1314.25"/>
        <lane id="wb_a.150_1" index="1" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="2550.00,1310.75 2477.67,1310.75"/>
        <lane id="wb_a.150_2" index="2" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="2550.00,1307.25 2477.67,1307.25"/>
        <lane id="wb_a.150_3" index="3" allow="passenger" speed="27.78" length="72.33" width="3.50" shape="2550.00,1303.75 2477.67,1303.75"/>
    </edge>
    <edge id="wb_a.50" from="wb_a.50" to="wb_a.100" priority="10" spreadType="center">
        <lane id="wb_a.50_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2650.00,1314.25 2600.00,1314.25"/>
        <lane id="wb_a.50_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2650.00,1310.75 2600.00,1310.75"/>
        <lane id="wb_a.50_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2650.00,1307.25 2600.00,1307.25"/>
        <lane id="wb_a.50_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2650.00,1303.75 2600.00,1303.75"/>
    </edge>
    <edge id="wb_b" from="wb_off" to="wb_b.50" priority="10" spreadType="center">
        <lane id="wb_b_0" index="0" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="2451.26,1314.25 2450.00,1314.25"/>
        <lane id="wb_b_1" index="1" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="2451.26,1310.75 2450.00,1310.75"/>
        <lane id="wb_b_2" index="2" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="2451.26,1307.25 2450.00,1307.25"/>
        <lane id="wb_b_3" index="3" allow="passenger" speed="27.78" length="1.26" width="3.50" shape="2451.26,1303.75 2450.00,1303.75"/>
    </edge>
    <edge id="wb_b.100" from="wb_b.100" to="wb_b.150" priority="10" spreadType="center">
        <lane id="wb_b.100_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2400.00,1314.25 2350.00,1314.25"/>
        <lane id="wb_b.100_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2400.00,1310.75 2350.00,1310.75"/>
        <lane id="wb_b.100_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2400.00,1307.25 2350.00,1307.25"/>
        <lane id="wb_b.100_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2400.00,1303.75 2350.00,1303.75"/>
    </edge>
    <edge id="wb_b.150" from="wb_b.150" to="wb_b.200" priority="10" spreadType="center">
        <lane id="wb_b.150_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2350.00,1314.25 2300.00,1314.25"/>
        <lane id="wb_b.150_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2350.00,1310.75 2300.00,1310.75"/>
        <lane id="wb_b.150_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2350.00,1307.25 2300.00,1307.25"/>
        <lane id="wb_b.150_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2350.00,1303.75 2300.00,1303.75"/>
    </edge>
    <edge id="wb_b.200" from="wb_b.200" to="wb_b.250" priority="10" spreadType="center">
        <lane id="wb_b.200_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2300.00,1314.25 2250.00,1314.25"/>
        <lane id="wb_b.200_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2300.00,1310.75 2250.00,1310.75"/>
        <lane id="wb_b.200_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2300.00,1307.25 2250.00,1307.25"/>
        <lane id="wb_b.200_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2300.00,1303.75 2250.00,1303.75"/>
    </edge>
    <edge id="wb_b.250" from="wb_b.250" to="wb_b.300" priority="10" spreadType="center">
        <lane id="wb_b.250_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2250.00,1314.25 2200.00,1314.25"/>
        <lane id="wb_b.250_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2250.00,1310.75 2200.00,1310.75"/>
        <lane id="wb_b.250_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2250.00,1307.25 2200.00,1307.25"/>
        <lane id="wb_b.250_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2250.00,1303.75 2200.00,1303.75"/>
    </edge>
    <edge id="wb_b.300" from="wb_b.300" to="wb_b.350" priority="10" spreadType="center">
        <lane id="wb_b.300_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2200.00,1314.25 2150.00,1314.25"/>
        <lane id="wb_b.300_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2200.00,1310.75 2150.00,1310.75"/>
        <lane id="wb_b.300_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2200.00,1307.25 2150.00,1307.25"/>
        <lane id="wb_b.300_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2200.00,1303.75 2150.00,1303.75"/>
    </edge>
    <edge id="wb_b.350" from="wb_b.350" to="wb_b.400" priority="10" spreadType="center">
        <lane id="wb_b.350_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2150.00,1314.25 2100.00,1314.25"/>
        <lane id="wb_b.350_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2150.00,1310.75 2100.00,1310.75"/>
        <lane id="wb_b.350_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2150.00,1307.25 2100.00,1307.25"/>
        <lane id="wb_b.350_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2150.00,1303.75 2100.00,1303.75"/>
    </edge>
    <edge id="wb_b.400" from="wb_b.400" to="wb_on" priority="10" spreadType="center">
        <lane id="wb_b.400_0" index="0" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="2100.00,1314.25 2096.38,1314.25"/>
        <lane id="wb_b.400_1" index="1" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="2100.00,1310.75 2096.38,1310.75"/>
        <lane id="wb_b.400_2" index="2" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="2100.00,1307.25 2096.38,1307.25"/>
        <lane id="wb_b.400_3" index="3" allow="passenger" speed="27.78" length="3.62" width="3.50" shape="2100.00,1303.75 2096.38,1303.75"/>
    </edge>
    <edge id="wb_b.50" from="wb_b.50" to="wb_b.100" priority="10" spreadType="center">
        <lane id="wb_b.50_0" index="0" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2450.00,1314.25 2400.00,1314.25"/>
        <lane id="wb_b.50_1" index="1" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2450.00,1310.75 2400.00,1310.75"/>
        <lane id="wb_b.50_2" index="2" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2450.00,1307.25 2400.00,1307.25"/>
        <lane id="wb_b.50_3" index="3" allow="passenger" speed="27.78" length="50.00" width="3.50" shape="2450.00,1303.75 2400.00,1303.75"/>
    </edge>
    <edge id="wb_c" from="wb_on" to="wb_c.49" priority="10" spreadType="center">
        <lane id="wb_c_0" index="0" allow="passenger" speed="27.78" length="69.92" width="3.50" shape="2070.52,1314.25 2000.60,1314.25"/>
        <lane id="wb_c_1" index="1" allow="passenger" speed="27.78" length="69.92" width="3.50" shape="2070.52,1310.75 2000.60,1310.75"/>
        <lane id="wb_c_2" index="2" allow="passenger" speed="27.78" length="69.92" width="3.50" shape="2070.52,1307.25 2000.60,1307.25"/>
        <lane id="wb_c_3" index="3" allow="passenger" speed="27.78" length="69.92" width="3.50" shape="2070.52,1303.75 2000.60,1303.75"/>
    </edge>
    <edge id="wb_c.1037" from="wb_c.1037" to="wb_c.1087" priority="10" spreadType="center">
        <lane id="wb_c.1037_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1335.75,783.69 1335.75,734.30"/>
        <lane id="wb_c.1037_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1339.25,783.69 1339.25,734.30"/>
        <lane id="wb_c.1037_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1342.75,783.69 1342.75,734.30"/>
        <lane id="wb_c.1037_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1346.25,783.69 1346.25,734.30"/>
    </edge>
    <edge id="wb_c.1087" from="wb_c.1087" to="wb_c.1136" priority="10" spreadType="center">
        <lane id="wb_c.1087_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1335.75,734.30 1335.75,684.90"/>
        <lane id="wb_c.1087_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1339.25,734.30 1339.25,684.90"/>
        <lane id="wb_c.1087_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1342.75,734.30 1342.75,684.90"/>
        <lane id="wb_c.1087_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1346.25,734.30 1346.25,684.90"/>
    </edge>
    <edge id="wb_c.1136" from="wb_c.1136" to="wb_c.1185" priority="10" spreadType="center">
        <lane id="wb_c.1136_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1335.75,684.90 1335.75,635.51"/>
        <lane id="wb_c.1136_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1339.25,684.90 1339.25,635.51"/>
        <lane id="wb_c.1136_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1342.75,684.90 1342.75,635.51"/>
        <lane id="wb_c.1136_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1346.25,684.90 1346.25,635.51"/>
    </edge>
    <edge id="wb_c.1185" from="wb_c.1185" to="wb_c.1235" priority="10" spreadType="center">
        <lane id="wb_c.1185_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1335.75,635.51 1335.75,586.11"/>
        <lane id="wb_c.1185_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1339.25,635.51 1339.25,586.11"/>
        <lane id="wb_c.1185_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1342.75,635.51 1342.75,586.11"/>
        <lane id="wb_c.1185_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1346.25,635.51 1346.25,586.11"/>
    </edge>
    <edge id="wb_c.1235" from="wb_c.1235" to="wb_c.1284" priority="10" spreadType="center">
        <lane id="wb_c.1235_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1335.75,586.11 1335.75,536.72"/>
        <lane id="wb_c.1235_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1339.25,586.11 1339.25,536.72"/>
        <lane id="wb_c.1235_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1342.75,586.11 1342.75,536.72"/>
        <lane id="wb_c.1235_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1346.25,586.11 1346.25,536.72"/>
    </edge>
    <edge id="wb_c.1284" from="wb_c.1284" to="wb_c.1334" priority="10" spreadType="center">
        <lane id="wb_c.1284_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1335.75,536.72 1335.75,487.32"/>
        <lane id="wb_c.1284_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1339.25,536.72 1339.25,487.32"/>
        <lane id="wb_c.1284_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1342.75,536.72 1342.75,487.32"/>
        <lane id="wb_c.1284_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1346.25,536.72 1346.25,487.32"/>
    </edge>
    <edge id="wb_c.1334" from="wb_c.1334" to="wb_c.1383" priority="10" spreadType="center" shape="1341.00,487.32 1341.00,448.04 1340.93,442.17 1340.83,437.93">
        <lane id="wb_c.1334_0" index="0" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1335.75,487.32 1335.75,448.05 1335.68,442.26 1335.58,438.20"/>
        <lane id="wb_c.1334_1" index="1" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1339.25,487.32 1339.25,448.04 1339.18,442.20 1339.08,438.12"/>
        <lane id="wb_c.1334_2" index="2" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1342.75,487.32 1342.75,448.04 1342.68,442.14 1342.58,438.04"/>
        <lane id="wb_c.1334_3" index="3" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="1346.25,487.32 1346.25,448.03 1346.18,442.08 1346.08,437.96"/>
    </edge>
    <edge id="wb_c.1383" from="wb_c.1383" to="wb_c.1432" priority="10" spreadType="center" shape="1340.83,437.93 1340.72,434.35 1340.57,430.44 1340.27,424.58 1339.89,418.72 1339.43,412.86 1338.90,407.02 1338.29,401.18 1337.60,395.35 1337.10,391.47 1336.72,388.73">
        <lane id="wb_c.1383_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1335.58,437.94 1335.47,434.53 1335.33,430.68 1335.03,424.88 1334.65,419.10 1334.20,413.30 1333.67,407.53 1333.07,401.76 1332.39,395.99 1331.90,392.16 1331.54,389.60"/>
        <lane id="wb_c.1383_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1339.08,437.83 1338.97,434.41 1338.82,430.52 1338.52,424.68 1338.14,418.85 1337.69,413.01 1337.16,407.19 1336.55,401.37 1335.86,395.56 1335.37,391.70 1335.01,389.12"/>
        <lane id="wb_c.1383_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1342.57,437.73 1342.47,434.29 1342.32,430.36 1342.02,424.48 1341.64,418.59 1341.17,412.71 1340.64,406.85 1340.03,400.99 1339.34,395.14 1338.83,391.24 1338.47,388.64"/>
        <lane id="wb_c.1383_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1346.07,437.62 1345.97,434.17 1345.81,430.20 1345.51,424.28 1345.13,418.34 1344.66,412.42 1344.13,406.51 1343.51,400.60 1342.81,394.71 1342.30,390.78 1341.94,388.16"/>
    </edge>
    <edge id="wb_c.1432" from="wb_c.1432" to="wb_c.1482" priority="10" spreadType="center" shape="1336.72,388.73 1336.28,385.66 1335.69,381.79 1334.75,375.99 1333.72,370.21 1332.62,364.44 1331.44,358.69 1330.19,352.96 1328.86,347.24 1327.93,343.44 1327.14,340.30">
        <lane id="wb_c.1432_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1331.50,389.33 1331.09,386.43 1330.50,382.61 1329.57,376.87 1328.56,371.16 1327.47,365.46 1326.30,359.78 1325.07,354.11 1323.75,348.45 1322.83,344.70 1322.09,341.73"/>
        <lane id="wb_c.1432_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1334.97,388.83 1334.55,385.92 1333.96,382.06 1333.02,376.28 1332.00,370.53 1330.90,364.78 1329.73,359.05 1328.48,353.34 1327.16,347.64 1326.23,343.86 1325.48,340.87"/>
        <lane id="wb_c.1432_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1338.43,388.33 1338.01,385.40 1337.42,381.52 1336.48,375.70 1335.44,369.89 1334.34,364.10 1333.15,358.33 1331.90,352.58 1330.56,346.84 1329.63,343.02 1328.87,340.02"/>
        <lane id="wb_c.1432_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1341.90,387.84 1341.47,384.89 1340.88,380.97 1339.93,375.11 1338.88,369.26 1337.77,363.42 1336.58,357.60 1335.31,351.81 1333.97,346.03 1333.03,342.18 1332.27,339.16"/>
    </edge>
    <edge id="wb_c.148" from="wb_c.148" to="wb_c.198" priority="10" spreadType="center">
        <lane id="wb_c.148_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1901.81,1314.25 1852.42,1314.25"/>
        <lane id="wb_c.148_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1901.81,1310.75 1852.42,1310.75"/>
        <lane id="wb_c.148_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1901.81,1307.25 1852.42,1307.25"/>
        <lane id="wb_c.148_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="1901.81,1303.75 1852.42,1303.75"/>
    </edge>
    <edge id="wb_c.1482" from="wb_c.1482" to="wb_c.1531" priority="10" spreadType="center" shape="1327.14,340.30 1326.48,337.75 1325.46,333.97 1323.88,328.32 1322.22,322.69 1320.49,317.08 1318.68,311.49 1316.80,305.93 1314.85,300.40 1313.50,296.72 1312.20,293.25">
        <lane id="wb_c.1482_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1322.02,341.47 1321.41,339.10 1320.40,335.37 1318.83,329.77 1317.19,324.21 1315.48,318.66 1313.70,313.14 1311.84,307.64 1309.91,302.17 1308.58,298.54 1307.34,295.23"/>
        <lane id="wb_c.1482_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1325.41,340.59 1324.79,338.20 1323.77,334.44 1322.20,328.80 1320.54,323.20 1318.82,317.61 1317.02,312.04 1315.15,306.50 1313.20,300.99 1311.86,297.33 1310.61,294.00"/>
        <lane id="wb_c.1482_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1328.80,339.72 1328.17,337.30 1327.15,333.50 1325.56,327.84 1323.90,322.18 1322.16,316.55 1320.34,310.94 1318.45,305.36 1316.50,299.81 1315.14,296.11 1313.89,292.77"/>
        <lane id="wb_c.1482_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1332.19,338.84 1331.55,336.40 1330.52,332.57 1328.93,326.87 1327.25,321.17 1325.50,315.50 1323.66,309.84 1321.76,304.22 1319.79,298.63 1318.42,294.90 1317.17,291.55"/>
    </edge>
    <edge id="wb_c.1531" from="wb_c.1531" to="wb_c.1581" priority="10" spreadType="center" shape="1312.20,293.25 1310.00,287.58 1307.80,282.14 1306.30,278.53 1304.76,274.93 1302.40,269.56 1299.96,264.22 1297.45,258.91 1294.87,253.64 1293.11,250.14 1292.10,248.16">
        <lane id="wb_c.1531_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1307.25,295.01 1305.12,289.51 1302.94,284.13 1301.46,280.57 1299.95,277.02 1297.61,271.71 1295.20,266.43 1292.72,261.19 1290.16,255.97 1288.42,252.51 1287.49,250.68"/>
        <lane id="wb_c.1531_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1310.52,293.75 1308.37,288.22 1306.18,282.80 1304.69,279.21 1303.16,275.63 1300.80,270.28 1298.37,264.96 1295.87,259.67 1293.30,254.42 1291.55,250.93 1290.61,249.09"/>
        <lane id="wb_c.1531_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1313.78,292.48 1311.63,286.94 1309.42,281.48 1307.91,277.85 1306.36,274.23 1304.00,268.84 1301.55,263.48 1299.03,258.15 1296.44,252.86 1294.67,249.35 1293.73,247.50"/>
        <lane id="wb_c.1531_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1317.04,291.21 1314.88,285.65 1312.66,280.15 1311.14,276.49 1309.57,272.84 1307.19,267.41 1304.72,262.01 1302.18,256.63 1299.58,251.31 1297.80,247.77 1296.84,245.91"/>
    </edge>
    <edge id="wb_c.1581" from="wb_c.1581" to="wb_c.1630" priority="10" spreadType="center" shape="1292.10,248.16 1290.42,244.92 1288.58,241.47 1285.77,236.31 1282.89,231.20 1279.94,226.12 1276.93,221.08 1273.85,216.08 1270.70,211.13 1268.57,207.85 1267.08,205.59">
        <lane id="wb_c.1581_0" index="0" allow="passenger" speed="27.78" length="49.11" width="3.50" shape="1287.37,250.44 1285.77,247.36 1283.96,243.96 1281.18,238.85 1278.33,233.81 1275.42,228.78 1272.44,223.80 1269.40,218.87 1266.28,213.96 1264.18,210.72 1262.78,208.60"/>
        <lane id="wb_c.1581_1" index="1" allow="passenger" speed="27.78" length="49.11" width="3.50" shape="1290.48,248.83 1288.87,245.73 1287.04,242.30 1284.24,237.16 1281.37,232.07 1278.43,227.01 1275.43,221.99 1272.37,217.01 1269.23,212.07 1267.11,208.81 1265.70,206.68"/>
        <lane id="wb_c.1581_2" index="2" allow="passenger" speed="27.78" length="49.11" width="3.50" shape="1293.58,247.22 1291.97,244.11 1290.12,240.64 1287.30,235.46 1284.41,230.33 1281.45,225.23 1278.43,220.17 1275.33,215.15 1272.17,210.19 1270.03,206.89 1268.62,204.75"/>
        <lane id="wb_c.1581_3" index="3" allow="passenger" speed="27.78" length="49.11" width="3.50" shape="1296.69,245.61 1295.07,242.48 1293.20,238.98 1290.36,233.77 1287.45,228.59 1284.46,223.46 1281.42,218.36 1278.30,213.29 1275.12,208.30 1272.96,204.98 1271.54,202.82"/>
    </edge>
    <edge id="wb_c.1630" from="wb_c.1630" to="wb_c.1679" priority="10" spreadType="center" shape="1267.08,205.59 1265.31,202.96 1263.11,199.73 1259.74,194.92 1256.32,190.15 1252.82,185.43 1249.27,180.76 1245.66,176.14 1241.98,171.56 1239.50,168.53 1237.46,166.10">
        <lane id="wb_c.1630_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1262.64,208.40 1260.96,205.90 1258.79,202.72 1255.46,197.96 1252.08,193.24 1248.62,188.58 1245.11,183.96 1241.55,179.40 1237.90,174.86 1235.46,171.88 1233.54,169.59"/>
        <lane id="wb_c.1630_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1265.55,206.44 1263.86,203.94 1261.67,200.73 1258.31,195.93 1254.91,191.18 1251.42,186.48 1247.88,181.83 1244.29,177.23 1240.62,172.66 1238.15,169.65 1236.22,167.34"/>
        <lane id="wb_c.1630_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1268.45,204.49 1266.76,201.98 1264.55,198.73 1261.17,193.91 1257.73,189.12 1254.22,184.38 1250.66,179.69 1247.03,175.05 1243.34,170.46 1240.85,167.41 1238.90,165.09"/>
        <lane id="wb_c.1630_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1271.35,202.54 1269.66,200.02 1267.43,196.74 1264.02,191.88 1260.56,187.06 1257.02,182.28 1253.43,177.56 1249.77,172.88 1246.06,168.26 1243.54,165.18 1241.58,162.84"/>
    </edge>
    <edge id="wb_c.1679" from="wb_c.1679" to="wb_c.1729" priority="10" spreadType="center" shape="1237.46,166.10 1235.72,164.04 1233.17,161.07 1229.29,156.66 1225.36,152.30 1221.37,148.00 1217.32,143.75 1213.21,139.55 1209.05,135.41 1206.25,132.68 1203.61,130.16">
        <lane id="wb_c.1679_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1233.35,169.37 1231.73,167.45 1229.21,164.52 1225.37,160.15 1221.49,155.84 1217.55,151.60 1213.54,147.40 1209.48,143.25 1205.36,139.15 1202.60,136.46 1200.09,134.06"/>
        <lane id="wb_c.1679_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1236.03,167.11 1234.39,165.18 1231.85,162.22 1227.98,157.82 1224.07,153.48 1220.10,149.20 1216.06,144.97 1211.97,140.78 1207.82,136.66 1205.03,133.94 1202.51,131.53"/>
        <lane id="wb_c.1679_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1238.70,164.86 1237.05,162.90 1234.49,159.92 1230.60,155.50 1226.65,151.12 1222.64,146.80 1218.58,142.53 1214.45,138.32 1210.28,134.16 1207.47,131.42 1204.93,129.00"/>
        <lane id="wb_c.1679_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1241.37,162.60 1239.71,160.63 1237.13,157.62 1233.21,153.17 1229.23,148.76 1225.19,144.40 1221.10,140.10 1216.94,135.85 1212.74,131.67 1209.90,128.90 1207.34,126.47"/>
    </edge>
    <edge id="wb_c.1729" from="wb_c.1729" to="wb_c.1778" priority="10" spreadType="center" shape="1203.61,130.16 1202.00,128.63 1199.14,125.96 1194.80,122.01 1190.40,118.12 1185.96,114.28 1181.47,110.50 1178.44,108.02 1175.40,105.56 1170.79,101.93 1165.96,98.22">
        <lane id="wb_c.1729_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1199.88,133.86 1198.41,132.46 1195.59,129.82 1191.29,125.92 1186.94,122.07 1182.55,118.27 1178.11,114.53 1175.13,112.09 1172.13,109.67 1167.57,106.07 1162.88,102.47"/>
        <lane id="wb_c.1729_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1202.30,131.33 1200.80,129.91 1197.96,127.25 1193.63,123.31 1189.25,119.44 1184.82,115.61 1180.35,111.84 1177.34,109.38 1174.31,106.93 1169.72,103.31 1165.01,99.70"/>
        <lane id="wb_c.1729_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1204.71,128.79 1203.20,127.35 1200.32,124.67 1195.97,120.71 1191.55,116.80 1187.10,112.95 1182.59,109.16 1179.54,106.66 1176.49,104.19 1171.86,100.55 1167.14,96.92"/>
        <lane id="wb_c.1729_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1207.12,126.25 1205.59,124.80 1202.69,122.10 1198.31,118.10 1193.86,114.17 1189.37,110.29 1184.83,106.47 1181.75,103.95 1178.67,101.45 1174.01,97.79 1169.27,94.15"/>
    </edge>
    <edge id="wb_c.1778" from="wb_c.1778" to="wb_c.1828" priority="10" spreadType="center" shape="1165.96,98.22 1163.00,96.00 1159.85,93.68 1155.08,90.26 1150.27,86.89 1145.41,83.59 1140.51,80.36 1135.57,77.19 1130.59,74.09 1127.24,72.06 1124.97,70.70">
        <lane id="wb_c.1778_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1162.69,102.33 1159.87,100.21 1156.77,97.93 1152.04,94.54 1147.29,91.21 1142.49,87.95 1137.65,84.76 1132.77,81.63 1127.84,78.56 1124.53,76.56 1122.40,75.28"/>
        <lane id="wb_c.1778_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1164.79,99.53 1161.96,97.40 1158.82,95.10 1154.07,91.69 1149.28,88.33 1144.44,85.04 1139.56,81.83 1134.64,78.67 1129.67,75.58 1126.34,73.56 1124.20,72.28"/>
        <lane id="wb_c.1778_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1166.89,96.73 1164.04,94.60 1160.88,92.26 1156.09,88.83 1151.26,85.45 1146.38,82.14 1141.46,78.89 1136.50,75.71 1131.51,72.60 1128.14,70.56 1126.00,69.28"/>
        <lane id="wb_c.1778_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1168.99,93.93 1166.13,91.79 1162.93,89.43 1158.12,85.98 1153.25,82.57 1148.33,79.23 1143.37,75.96 1138.37,72.75 1133.34,69.62 1129.95,67.56 1127.80,66.27"/>
    </edge>
    <edge id="wb_c.1828" from="wb_c.1828" to="wb_c.1877" priority="10" spreadType="center" shape="1124.97,70.70 1122.19,69.06 1118.80,67.11 1113.69,64.23 1108.53,61.42 1103.34,58.68 1098.12,56.01 1092.85,53.40 1087.56,50.87 1084.01,49.22 1081.17,47.93">
        <lane id="wb_c.1828_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1122.17,75.15 1119.55,73.60 1116.21,71.67 1111.15,68.82 1106.05,66.05 1100.92,63.34 1095.76,60.70 1090.55,58.12 1085.32,55.62 1081.82,53.99 1079.13,52.77"/>
        <lane id="wb_c.1828_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1123.95,72.13 1121.31,70.57 1117.94,68.63 1112.84,65.76 1107.70,62.96 1102.53,60.23 1097.33,57.57 1092.08,54.97 1086.81,52.45 1083.28,50.81 1080.58,49.58"/>
        <lane id="wb_c.1828_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1125.73,69.12 1123.07,67.55 1119.66,65.59 1114.54,62.70 1109.36,59.88 1104.15,57.13 1098.91,54.45 1093.62,51.83 1088.31,49.29 1084.74,47.63 1082.03,46.40"/>
        <lane id="wb_c.1828_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1127.51,66.10 1124.83,64.52 1121.39,62.55 1116.23,59.64 1111.01,56.79 1105.76,54.02 1100.48,51.32 1095.15,48.68 1089.80,46.12 1086.20,44.45 1083.48,43.21"/>
    </edge>
    <edge id="wb_c.1877" from="wb_c.1877" to="wb_c.1926" priority="10" spreadType="center" shape="1081.17,47.93 1078.66,46.81 1075.07,45.24 1069.67,42.94 1064.23,40.72 1058.77,38.57 1053.28,36.49 1047.76,34.49 1042.22,32.56 1038.51,31.32 1035.09,30.20">
        <lane id="wb_c.1877_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1078.89,52.66 1076.54,51.61 1072.99,50.06 1067.65,47.79 1062.28,45.59 1056.88,43.47 1051.46,41.41 1046.00,39.44 1040.52,37.53 1036.86,36.30 1033.60,35.24"/>
        <lane id="wb_c.1877_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1080.32,49.47 1077.95,48.41 1074.38,46.85 1069.00,44.56 1063.58,42.34 1058.14,40.20 1052.67,38.13 1047.17,36.14 1041.65,34.22 1037.96,32.98 1034.69,31.91"/>
        <lane id="wb_c.1877_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1081.75,46.27 1079.37,45.21 1075.76,43.63 1070.34,41.32 1064.88,39.10 1059.40,36.94 1053.89,34.85 1048.35,32.84 1042.79,30.90 1039.06,29.66 1035.78,28.58"/>
        <lane id="wb_c.1877_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1083.17,43.07 1080.78,42.01 1077.15,40.42 1071.69,38.09 1066.18,35.85 1060.66,33.67 1055.10,31.57 1049.52,29.54 1043.92,27.59 1040.16,26.34 1036.86,25.26"/>
    </edge>
    <edge id="wb_c.1926" from="wb_c.1926" to="wb_c.1976" priority="10" spreadType="center" shape="1035.09,30.20 1032.92,29.51 1029.18,28.35 1023.56,26.66 1017.92,25.06 1012.25,23.52 1008.46,22.54 1004.66,21.60 998.95,20.24 993.22,18.96 987.32,17.73">
        <lane id="wb_c.1926_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1033.36,35.16 1031.35,34.52 1027.65,33.37 1022.09,31.70 1016.52,30.12 1010.90,28.59 1007.17,27.63 1003.43,26.70 997.77,25.36 992.11,24.09 986.39,22.90"/>
        <lane id="wb_c.1926_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1034.42,31.82 1032.40,31.18 1028.67,30.02 1023.07,28.34 1017.45,26.75 1011.80,25.21 1008.03,24.24 1004.25,23.30 998.56,21.95 992.85,20.67 987.11,19.47"/>
        <lane id="wb_c.1926_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1035.48,28.49 1033.44,27.84 1029.69,26.68 1024.05,24.98 1018.39,23.37 1012.70,21.83 1008.89,20.84 1005.07,19.90 999.34,18.53 993.59,17.25 987.82,16.05"/>
        <lane id="wb_c.1926_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1036.54,25.15 1034.49,24.50 1030.71,23.33 1025.03,21.62 1019.32,20.00 1013.60,18.45 1009.75,17.45 1005.89,16.50 1000.13,15.12 994.33,13.83 988.54,12.62"/>
    </edge>
    <edge id="wb_c.1976" from="wb_c.1976" to="wb_c.2025" priority="10" spreadType="center" shape="987.32,17.73 983.63,17.00 979.79,16.28 974.01,15.25 968.21,14.31 962.41,13.44 956.59,12.65 950.76,11.93 944.93,11.30 941.03,10.91 938.46,10.68">
        <lane id="wb_c.1976_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="986.16,22.85 982.64,22.16 978.85,21.45 973.13,20.43 967.40,19.50 961.67,18.64 955.92,17.86 950.16,17.15 944.38,16.52 940.53,16.14 938.14,15.92"/>
        <lane id="wb_c.1976_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="986.84,19.42 983.30,18.72 979.48,18.00 973.72,16.98 967.94,16.04 962.16,15.17 956.37,14.39 950.56,13.67 944.75,13.04 940.86,12.65 938.45,12.44"/>
        <lane id="wb_c.1976_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="987.51,15.98 983.96,15.28 980.10,14.56 974.30,13.52 968.48,12.58 962.66,11.71 956.81,10.91 950.96,10.19 945.11,9.56 941.20,9.17 938.76,8.95"/>
        <lane id="wb_c.1976_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="988.19,12.55 984.62,11.84 980.73,11.11 974.89,10.07 969.02,9.12 963.15,8.24 957.26,7.44 951.36,6.71 945.48,6.08 941.53,5.68 939.08,5.46"/>
    </edge>
    <edge id="wb_c.198" from="wb_c.198" to="wb_c.247" priority="10" spreadType="center">
        <lane id="wb_c.198_0" index="0" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1852.42,1314.25 1803.17,1314.25"/>
        <lane id="wb_c.198_1" index="1" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1852.42,1310.75 1803.17,1310.75"/>
        <lane id="wb_c.198_2" index="2" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1852.42,1307.25 1803.17,1307.25"/>
        <lane id="wb_c.198_3" index="3" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1852.42,1303.75 1803.17,1303.75"/>
    </edge>
    <edge id="wb_c.2025" from="wb_c.2025" to="wb_c.2075" priority="10" spreadType="center" shape="938.46,10.68 933.24,10.25 927.38,9.85 921.52,9.52 915.65,9.28 909.78,9.11 903.91,9.02 900.00,9.00 889.12,9.00">
        <lane id="wb_c.2025_0" index="0" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="937.88,15.90 932.85,15.49 927.05,15.09 921.27,14.76 915.47,14.53 909.66,14.36 903.85,14.27 899.99,14.25 889.12,14.25"/>
        <lane id="wb_c.2025_1" index="1" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="938.17,12.41 933.11,12.00 927.27,11.60 921.44,11.27 915.59,11.03 909.74,10.86 903.89,10.77 900.00,10.75 889.12,10.75"/>
        <lane id="wb_c.2025_2" index="2" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="938.46,8.92 933.37,8.50 927.49,8.10 921.60,7.77 915.71,7.53 909.82,7.36 903.93,7.27 900.00,7.25 889.12,7.25"/>
        <lane id="wb_c.2025_3" index="3" allow="passenger" speed="27.78" length="49.24" width="3.50" shape="938.74,5.44 933.63,5.01 927.71,4.61 921.77,4.28 915.83,4.03 909.90,3.86 903.97,3.77 900.01,3.75 889.12,3.75"/>
    </edge>
    <edge id="wb_c.2075" from="wb_c.2075" to="wb_c.2124" priority="10" spreadType="center">
        <lane id="wb_c.2075_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="889.12,14.25 839.72,14.25"/>
        <lane id="wb_c.2075_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="889.12,10.75 839.72,10.75"/>
        <lane id="wb_c.2075_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="889.12,7.25 839.72,7.25"/>
        <lane id="wb_c.2075_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="889.12,3.75 839.72,3.75"/>
    </edge>
    <edge id="wb_c.2124" from="wb_c.2124" to="wb_c.2173" priority="10" spreadType="center">
        <lane id="wb_c.2124_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="839.72,14.25 790.32,14.25"/>
        <lane id="wb_c.2124_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="839.72,10.75 790.32,10.75"/>
        <lane id="wb_c.2124_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="839.72,7.25 790.32,7.25"/>
        <lane id="wb_c.2124_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="839.72,3.75 790.32,3.75"/>
    </edge>
    <edge id="wb_c.2173" from="wb_c.2173" to="wb_c.2223" priority="10" spreadType="center">
        <lane id="wb_c.2173_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="790.32,14.25 740.93,14.25"/>
        <lane id="wb_c.2173_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="790.32,10.75 740.93,10.75"/>
        <lane id="wb_c.2173_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="790.32,7.25 740.93,7.25"/>
        <lane id="wb_c.2173_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="790.32,3.75 740.93,3.75"/>
    </edge>
    <edge id="wb_c.2223" from="wb_c.2223" to="wb_c.2272" priority="10" spreadType="center">
        <lane id="wb_c.2223_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="740.93,14.25 691.53,14.25"/>
        <lane id="wb_c.2223_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="740.93,10.75 691.53,10.75"/>
        <lane id="wb_c.2223_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="740.93,7.25 691.53,7.25"/>
        <lane id="wb_c.2223_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="740.93,3.75 691.53,3.75"/>
    </edge>
    <edge id="wb_c.2272" from="wb_c.2272" to="wb_c.2322" priority="10" spreadType="center">
        <lane id="wb_c.2272_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="691.53,14.25 642.14,14.25"/>
        <lane id="wb_c.2272_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="691.53,10.75 642.14,10.75"/>
        <lane id="wb_c.2272_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="691.53,7.25 642.14,7.25"/>
        <lane id="wb_c.2272_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="691.53,3.75 642.14,3.75"/>
    </edge>
    <edge id="wb_c.2322" from="wb_c.2322" to="wb_c.2371" priority="10" spreadType="center">
        <lane id="wb_c.2322_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="642.14,14.25 592.74,14.25"/>
        <lane id="wb_c.2322_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="642.14,10.75 592.74,10.75"/>
        <lane id="wb_c.2322_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="642.14,7.25 592.74,7.25"/>
        <lane id="wb_c.2322_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="642.14,3.75 592.74,3.75"/>
    </edge>
    <edge id="wb_c.2371" from="wb_c.2371" to="wb_c.2420" priority="10" spreadType="center">
        <lane id="wb_c.2371_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="592.74,14.25 543.35,14.25"/>
        <lane id="wb_c.2371_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="592.74,10.75 543.35,10.75"/>
        <lane id="wb_c.2371_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="592.74,7.25 543.35,7.25"/>
        <lane id="wb_c.2371_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="592.74,3.75 543.35,3.75"/>
    </edge>
    <edge id="wb_c.2420" from="wb_c.2420" to="wb_c.2470" priority="10" spreadType="center">
        <lane id="wb_c.2420_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="543.35,14.25 493.95,14.25"/>
        <lane id="wb_c.2420_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="543.35,10.75 493.95,10.75"/>
        <lane id="wb_c.2420_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="543.35,7.25 493.95,7.25"/>
        <lane id="wb_c.2420_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="543.35,3.75 493.95,3.75"/>
    </edge>
    <edge id="wb_c.247" from="wb_c.247" to="wb_c.296" priority="10" spreadType="center" shape="1803.02,1309.00 1795.93,1308.98 1789.82,1308.89 1783.71,1308.71 1777.60,1308.45 1771.50,1308.12 1765.41,1307.70 1759.32,1307.19 1753.71,1306.66">
        <lane id="wb_c.247_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1802.86,1314.25 1795.89,1314.23 1789.70,1314.14 1783.52,1313.96 1777.35,1313.69 1771.18,1313.36 1765.01,1312.93 1758.86,1312.42 1753.36,1311.90"/>
        <lane id="wb_c.247_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1802.87,1310.75 1795.92,1310.73 1789.78,1310.64 1783.65,1310.46 1777.52,1310.20 1771.39,1309.87 1765.28,1309.44 1759.17,1308.93 1753.69,1308.42"/>
        <lane id="wb_c.247_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1802.88,1307.25 1795.94,1307.23 1789.86,1307.14 1783.77,1306.96 1777.68,1306.70 1771.61,1306.37 1765.54,1305.96 1759.47,1305.45 1754.02,1304.93"/>
        <lane id="wb_c.247_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1802.88,1303.75 1795.97,1303.73 1789.94,1303.64 1783.90,1303.46 1777.85,1303.21 1771.82,1302.88 1765.81,1302.47 1759.78,1301.96 1754.35,1301.45"/>
    </edge>
    <edge id="wb_c.2470" from="wb_c.2470" to="wb_c.2519" priority="10" spreadType="center">
        <lane id="wb_c.2470_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="493.95,14.25 444.56,14.25"/>
        <lane id="wb_c.2470_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="493.95,10.75 444.56,10.75"/>
        <lane id="wb_c.2470_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="493.95,7.25 444.56,7.25"/>
        <lane id="wb_c.2470_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="493.95,3.75 444.56,3.75"/>
    </edge>
    <edge id="wb_c.2519" from="wb_c.2519" to="wb_c.2569" priority="10" spreadType="center">
        <lane id="wb_c.2519_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="444.56,14.25 395.16,14.25"/>
        <lane id="wb_c.2519_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="444.56,10.75 395.16,10.75"/>
        <lane id="wb_c.2519_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="444.56,7.25 395.16,7.25"/>
        <lane id="wb_c.2519_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="444.56,3.75 395.16,3.75"/>
    </edge>
    <edge id="wb_c.2569" from="wb_c.2569" to="wb_c.2618" priority="10" spreadType="center">
        <lane id="wb_c.2569_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="395.16,14.25 345.77,14.25"/>
        <lane id="wb_c.2569_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="395.16,10.75 345.77,10.75"/>
        <lane id="wb_c.2569_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="395.16,7.25 345.77,7.25"/>
        <lane id="wb_c.2569_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="395.16,3.75 345.77,3.75"/>
    </edge>
    <edge id="wb_c.2618" from="wb_c.2618" to="wb_c.2667" priority="10" spreadType="center">
        <lane id="wb_c.2618_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="345.77,14.25 296.37,14.25"/>
        <lane id="wb_c.2618_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="345.77,10.75 296.37,10.75"/>
        <lane id="wb_c.2618_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="345.77,7.25 296.37,7.25"/>
        <lane id="wb_c.2618_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="345.77,3.75 296.37,3.75"/>
    </edge>
    <edge id="wb_c.2667" from="wb_c.2667" to="wb_c.2717" priority="10" spreadType="center">
        <lane id="wb_c.2667_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="296.37,14.25 246.98,14.25"/>
        <lane id="wb_c.2667_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="296.37,10.75 246.98,10.75"/>
        <lane id="wb_c.2667_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="296.37,7.25 246.98,7.25"/>
        <lane id="wb_c.2667_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="296.37,3.75 246.98,3.75"/>
    </edge>
    <edge id="wb_c.2717" from="wb_c.2717" to="wb_c.2766" priority="10" spreadType="center">
        <lane id="wb_c.2717_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="246.98,14.25 197.58,14.25"/>
        <lane id="wb_c.2717_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="246.98,10.75 197.58,10.75"/>
        <lane id="wb_c.2717_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="246.98,7.25 197.58,7.25"/>
        <lane id="wb_c.2717_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="246.98,3.75 197.58,3.75"/>
    </edge>
    <edge id="wb_c.2766" from="wb_c.2766" to="wb_c.2816" priority="10" spreadType="center">
        <lane id="wb_c.2766_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="197.58,14.25 148.19,14.25"/>
        <lane id="wb_c.2766_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="197.58,10.75 148.19,10.75"/>
        <lane id="wb_c.2766_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="197.58,7.25 148.19,7.25"/>
        <lane id="wb_c.2766_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="197.58,3.75 148.19,3.75"/>
    </edge>
    <edge id="wb_c.2816" from="wb_c.2816" to="wb_c.2865" priority="10" spreadType="center">
        <lane id="wb_c.2816_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="148.19,14.25 98.79,14.25"/>
        <lane id="wb_c.2816_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="148.19,10.75 98.79,10.75"/>
        <lane id="wb_c.2816_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="148.19,7.25 98.79,7.25"/>
        <lane id="wb_c.2816_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="148.19,3.75 98.79,3.75"/>
    </edge>
    <edge id="wb_c.2865" from="wb_c.2865" to="wb_c.2914" priority="10" spreadType="center">
        <lane id="wb_c.2865_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="98.79,14.25 49.40,14.25"/>
        <lane id="wb_c.2865_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="98.79,10.75 49.40,10.75"/>
        <lane id="wb_c.2865_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="98.79,7.25 49.40,7.25"/>
        <lane id="wb_c.2865_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="98.79,3.75 49.40,3.75"/>
    </edge>
    <edge id="wb_c.2914" from="wb_c.2914" to="wb1" priority="10" spreadType="center">
        <lane id="wb_c.2914_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="49.40,14.25 0.00,14.25"/>
        <lane id="wb_c.2914_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="49.40,10.75 0.00,10.75"/>
        <lane id="wb_c.2914_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="49.40,7.25 0.00,7.25"/>
        <lane id="wb_c.2914_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="49.40,3.75 0.00,3.75"/>
    </edge>
    <edge id="wb_c.296" from="wb_c.296" to="wb_c.346" priority="10" spreadType="center" shape="1753.71,1306.66 1751.21,1306.40 1747.16,1305.95 1741.10,1305.20 1735.04,1304.38 1729.00,1303.48 1722.97,1302.49 1716.96,1301.42 1710.95,1300.28 1704.93,1299.05">
        <lane id="wb_c.296_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1753.02,1311.87 1750.64,1311.62 1746.54,1311.16 1740.43,1310.41 1734.30,1309.58 1728.19,1308.67 1722.08,1307.66 1716.01,1306.58 1709.94,1305.43 1704.02,1304.22"/>
        <lane id="wb_c.296_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1753.38,1308.39 1751.02,1308.14 1746.95,1307.69 1740.88,1306.94 1734.79,1306.11 1728.73,1305.21 1722.67,1304.21 1716.64,1303.14 1710.61,1302.00 1704.72,1300.79"/>
        <lane id="wb_c.296_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1753.74,1304.90 1751.40,1304.66 1747.37,1304.21 1741.32,1303.46 1735.29,1302.65 1729.27,1301.75 1723.27,1300.77 1717.28,1299.70 1711.29,1298.56 1705.42,1297.36"/>
        <lane id="wb_c.296_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1754.11,1301.42 1751.78,1301.18 1747.78,1300.74 1741.77,1299.99 1735.78,1299.18 1729.81,1298.29 1723.86,1297.32 1717.91,1296.26 1711.96,1295.13 1706.12,1293.94"/>
    </edge>
    <edge id="wb_c.346" from="wb_c.346" to="wb_c.395" priority="10" spreadType="center" shape="1704.93,1299.05 1699.00,1297.75 1693.05,1296.36 1687.11,1294.90 1681.20,1293.36 1675.31,1291.74 1669.44,1290.04 1663.60,1288.26 1659.71,1287.04 1657.25,1286.24">
        <lane id="wb_c.346_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1703.66,1304.15 1697.84,1302.87 1691.83,1301.47 1685.82,1299.99 1679.84,1298.43 1673.88,1296.79 1667.94,1295.07 1662.05,1293.28 1658.12,1292.04 1655.77,1291.28"/>
        <lane id="wb_c.346_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1704.41,1300.73 1698.61,1299.46 1692.64,1298.06 1686.68,1296.60 1680.75,1295.05 1674.83,1293.42 1668.94,1291.72 1663.08,1289.93 1659.18,1288.71 1656.85,1287.95"/>
        <lane id="wb_c.346_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1705.16,1297.31 1699.39,1296.04 1693.46,1294.66 1687.54,1293.20 1681.65,1291.67 1675.79,1290.06 1669.94,1288.36 1664.12,1286.59 1660.24,1285.37 1657.93,1284.62"/>
        <lane id="wb_c.346_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1705.91,1293.89 1700.16,1292.63 1694.27,1291.25 1688.40,1289.81 1682.56,1288.29 1676.74,1286.69 1670.94,1285.01 1665.15,1283.24 1661.30,1282.04 1659.02,1281.29"/>
    </edge>
    <edge id="wb_c.395" from="wb_c.395" to="wb_c.445" priority="10" spreadType="center" shape="1657.25,1286.24 1651.98,1284.48 1646.21,1282.47 1640.46,1280.38 1634.75,1278.22 1629.06,1275.98 1623.41,1273.67 1617.78,1271.28 1614.05,1269.65 1611.22,1268.38">
        <lane id="wb_c.395_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1655.45,1291.17 1650.28,1289.45 1644.45,1287.42 1638.63,1285.30 1632.86,1283.12 1627.11,1280.85 1621.39,1278.52 1615.71,1276.10 1611.93,1274.45 1609.21,1273.23"/>
        <lane id="wb_c.395_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1656.55,1287.85 1651.41,1286.14 1645.62,1284.12 1639.85,1282.02 1634.12,1279.85 1628.41,1277.60 1622.74,1275.29 1617.09,1272.89 1613.34,1271.25 1610.64,1270.04"/>
        <lane id="wb_c.395_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1657.66,1284.53 1652.55,1282.82 1646.80,1280.82 1641.07,1278.74 1635.38,1276.59 1629.71,1274.36 1624.08,1272.05 1618.47,1269.67 1614.76,1268.05 1612.07,1266.84"/>
        <lane id="wb_c.395_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1658.77,1281.21 1653.68,1279.51 1647.97,1277.52 1642.29,1275.46 1636.64,1273.32 1631.01,1271.11 1625.43,1268.82 1619.85,1266.46 1616.17,1264.85 1613.51,1263.65"/>
    </edge>
    <edge id="wb_c.445" from="wb_c.445" to="wb_c.494" priority="10" spreadType="center" shape="1611.22,1268.38 1608.48,1267.14 1604.79,1265.42 1599.28,1262.78 1593.80,1260.08 1588.36,1257.29 1582.96,1254.44 1577.59,1251.52 1572.27,1248.52 1567.37,1245.68">
        <lane id="wb_c.445_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1608.92,1273.10 1606.28,1271.91 1602.54,1270.16 1596.99,1267.50 1591.44,1264.77 1585.94,1261.95 1580.48,1259.07 1575.05,1256.11 1569.67,1253.08 1564.87,1250.30"/>
        <lane id="wb_c.445_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1610.36,1269.91 1607.75,1268.73 1604.04,1267.00 1598.52,1264.35 1593.01,1261.64 1587.55,1258.84 1582.13,1255.98 1576.74,1253.05 1571.40,1250.04 1566.62,1247.27"/>
        <lane id="wb_c.445_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1611.80,1266.72 1609.21,1265.55 1605.54,1263.84 1600.04,1261.21 1594.59,1258.52 1589.17,1255.74 1583.79,1252.90 1578.44,1249.99 1573.14,1247.00 1568.38,1244.24"/>
        <lane id="wb_c.445_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1613.25,1263.54 1610.68,1262.37 1607.04,1260.68 1601.57,1258.06 1596.16,1255.39 1590.78,1252.63 1585.44,1249.81 1580.13,1246.93 1574.87,1243.96 1570.13,1241.21"/>
    </edge>
    <edge id="wb_c.49" from="wb_c.49" to="wb_c.99" priority="10" spreadType="center">
        <lane id="wb_c.49_0" index="0" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2000.60,1314.25 1951.21,1314.25"/>
        <lane id="wb_c.49_1" index="1" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2000.60,1310.75 1951.21,1310.75"/>
        <lane id="wb_c.49_2" index="2" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2000.60,1307.25 1951.21,1307.25"/>
        <lane id="wb_c.49_3" index="3" allow="passenger" speed="27.78" length="49.39" width="3.50" shape="2000.60,1303.75 1951.21,1303.75"/>
    </edge>
    <edge id="wb_c.494" from="wb_c.494" to="wb_c.543" priority="10" spreadType="center" shape="1567.37,1245.68 1565.23,1244.42 1561.74,1242.32 1556.54,1239.11 1551.38,1235.84 1546.26,1232.49 1541.20,1229.08 1536.17,1225.60 1531.20,1222.06 1526.22,1218.41">
        <lane id="wb_c.494_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1564.58,1250.13 1562.54,1248.93 1559.00,1246.80 1553.76,1243.56 1548.54,1240.25 1543.36,1236.86 1538.24,1233.42 1533.15,1229.90 1528.13,1226.32 1523.23,1222.73"/>
        <lane id="wb_c.494_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1566.35,1247.11 1564.33,1245.92 1560.83,1243.81 1555.61,1240.59 1550.43,1237.31 1545.29,1233.95 1540.21,1230.53 1535.16,1227.03 1530.18,1223.48 1525.30,1219.91"/>
        <lane id="wb_c.494_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1568.13,1244.10 1566.13,1242.92 1562.65,1240.83 1557.47,1237.63 1552.33,1234.37 1547.23,1231.03 1542.19,1227.63 1537.18,1224.17 1532.22,1220.64 1527.37,1217.08"/>
        <lane id="wb_c.494_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1569.91,1241.08 1567.92,1239.91 1564.48,1237.84 1559.32,1234.66 1554.22,1231.43 1549.16,1228.12 1544.16,1224.74 1539.19,1221.30 1534.27,1217.80 1529.44,1214.26"/>
    </edge>
    <edge id="wb_c.543" from="wb_c.543" to="wb_c.593" priority="10" spreadType="center" shape="1526.22,1218.41 1521.39,1214.77 1516.56,1211.03 1511.78,1207.22 1507.05,1203.35 1502.37,1199.42 1497.74,1195.43 1493.17,1191.38 1490.15,1188.64 1488.23,1186.87">
        <lane id="wb_c.543_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1522.94,1222.51 1518.20,1218.94 1513.32,1215.16 1508.48,1211.30 1503.70,1207.39 1498.97,1203.42 1494.29,1199.38 1489.67,1195.29 1486.61,1192.52 1484.78,1190.83"/>
        <lane id="wb_c.543_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1525.05,1219.72 1520.33,1216.16 1515.48,1212.41 1510.68,1208.58 1505.93,1204.70 1501.24,1200.75 1496.59,1196.75 1492.00,1192.68 1488.97,1189.93 1487.15,1188.26"/>
        <lane id="wb_c.543_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1527.16,1216.92 1522.45,1213.38 1517.64,1209.65 1512.88,1205.86 1508.17,1202.00 1503.50,1198.09 1498.89,1194.11 1494.34,1190.08 1491.33,1187.35 1489.53,1185.68"/>
        <lane id="wb_c.543_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1529.26,1214.13 1524.58,1210.60 1519.80,1206.90 1515.08,1203.14 1510.40,1199.31 1505.77,1195.42 1501.19,1191.48 1496.67,1187.47 1493.69,1184.76 1491.90,1183.11"/>
    </edge>
    <edge id="wb_c.593" from="wb_c.593" to="wb_c.642" priority="10" spreadType="center" shape="1488.23,1186.87 1484.19,1183.09 1479.79,1178.85 1475.44,1174.56 1471.15,1170.21 1466.91,1165.81 1462.74,1161.34 1458.62,1156.83 1455.92,1153.79 1453.85,1151.44">
        <lane id="wb_c.593_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1484.53,1190.60 1480.57,1186.90 1476.13,1182.61 1471.73,1178.27 1467.39,1173.87 1463.10,1169.42 1458.88,1164.90 1454.72,1160.35 1451.99,1157.27 1450.01,1155.02"/>
        <lane id="wb_c.593_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1486.93,1188.05 1482.98,1184.36 1478.57,1180.10 1474.20,1175.80 1469.90,1171.43 1465.64,1167.01 1461.45,1162.53 1457.32,1158.00 1454.61,1154.95 1452.63,1152.71"/>
        <lane id="wb_c.593_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1489.32,1185.49 1485.40,1181.82 1481.01,1177.60 1476.68,1173.32 1472.40,1168.99 1468.18,1164.61 1464.03,1160.15 1459.92,1155.66 1457.23,1152.63 1455.26,1150.39"/>
        <lane id="wb_c.593_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1491.71,1182.93 1487.81,1179.28 1483.45,1175.09 1479.15,1170.85 1474.91,1166.55 1470.72,1162.20 1466.60,1157.78 1462.52,1153.31 1459.85,1150.31 1457.89,1148.08"/>
    </edge>
    <edge id="wb_c.642" from="wb_c.642" to="wb_c.692" priority="10" spreadType="center" shape="1453.85,1151.44 1451.90,1149.18 1449.26,1146.08 1445.35,1141.38 1441.50,1136.64 1437.72,1131.84 1434.00,1126.99 1430.34,1122.10 1426.76,1117.15 1423.48,1112.51">
        <lane id="wb_c.642_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1449.78,1154.76 1447.91,1152.59 1445.24,1149.46 1441.29,1144.71 1437.40,1139.92 1433.57,1135.06 1429.82,1130.16 1426.11,1125.21 1422.49,1120.20 1419.28,1115.66"/>
        <lane id="wb_c.642_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1452.43,1152.47 1450.57,1150.32 1447.92,1147.21 1444.00,1142.49 1440.13,1137.73 1436.34,1132.91 1432.61,1128.05 1428.93,1123.14 1425.34,1118.17 1422.14,1113.64"/>
        <lane id="wb_c.642_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1455.08,1150.19 1453.23,1148.04 1450.60,1144.95 1446.70,1140.27 1442.87,1135.55 1439.10,1130.77 1435.39,1125.93 1431.75,1121.06 1428.18,1116.13 1424.99,1111.62"/>
        <lane id="wb_c.642_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1457.73,1147.90 1455.89,1145.77 1453.28,1142.70 1449.41,1138.05 1445.60,1133.36 1441.87,1128.62 1438.18,1123.82 1434.57,1118.99 1431.03,1114.10 1427.85,1109.60"/>
    </edge>
    <edge id="wb_c.692" from="wb_c.692" to="wb_c.741" priority="10" spreadType="center" shape="1423.48,1112.51 1422.07,1110.48 1419.78,1107.12 1416.39,1102.04 1413.07,1096.91 1409.81,1091.73 1406.63,1086.52 1403.52,1081.26 1400.47,1075.96 1397.46,1070.55">
        <lane id="wb_c.692_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1419.08,1115.38 1417.74,1113.45 1415.42,1110.05 1412.00,1104.92 1408.64,1099.73 1405.35,1094.50 1402.13,1089.22 1398.99,1083.91 1395.90,1078.55 1392.94,1073.23"/>
        <lane id="wb_c.692_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1421.96,1113.39 1420.63,1111.47 1418.33,1108.10 1414.93,1103.00 1411.59,1097.85 1408.32,1092.65 1405.13,1087.42 1402.01,1082.14 1398.95,1076.82 1396.00,1071.53"/>
        <lane id="wb_c.692_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1424.83,1111.39 1423.51,1109.49 1421.23,1106.14 1417.85,1101.08 1414.55,1095.97 1411.30,1090.81 1408.13,1085.62 1405.03,1080.38 1401.99,1075.10 1399.06,1069.83"/>
        <lane id="wb_c.692_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1427.71,1109.39 1426.40,1107.51 1424.14,1104.19 1420.78,1099.16 1417.50,1094.09 1414.27,1088.96 1411.13,1083.82 1408.05,1078.61 1405.04,1073.37 1402.12,1068.13"/>
    </edge>
    <edge id="wb_c.741" from="wb_c.741" to="wb_c.790" priority="10" spreadType="center" shape="1397.46,1070.55 1394.60,1065.25 1391.77,1059.83 1389.01,1054.38 1386.33,1048.89 1383.72,1043.37 1381.18,1037.81 1378.72,1032.22 1377.12,1028.47 1376.10,1026.04">
        <lane id="wb_c.741_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1392.77,1072.91 1389.96,1067.71 1387.10,1062.23 1384.31,1056.72 1381.60,1051.16 1378.96,1045.58 1376.39,1039.96 1373.91,1034.31 1372.29,1030.52 1371.32,1028.21"/>
        <lane id="wb_c.741_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1395.85,1071.25 1393.05,1066.07 1390.21,1060.63 1387.44,1055.16 1384.75,1049.65 1382.13,1044.11 1379.58,1038.53 1377.12,1032.92 1375.51,1029.15 1374.54,1026.85"/>
        <lane id="wb_c.741_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1398.93,1069.59 1396.15,1064.43 1393.33,1059.03 1390.58,1053.60 1387.91,1048.13 1385.31,1042.63 1382.78,1037.09 1380.32,1031.52 1378.73,1027.79 1377.77,1025.50"/>
        <lane id="wb_c.741_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1402.01,1067.93 1399.24,1062.79 1396.44,1057.43 1393.71,1052.04 1391.06,1046.62 1388.48,1041.16 1385.97,1035.66 1383.53,1030.13 1381.95,1026.42 1381.00,1024.14"/>
    </edge>
    <edge id="wb_c.790" from="wb_c.790" to="wb_c.840" priority="10" spreadType="center" shape="1376.10,1026.04 1374.02,1020.94 1371.78,1015.25 1369.62,1009.54 1367.53,1003.79 1365.52,998.02 1363.59,992.23 1361.74,986.40 1360.54,982.51 1359.65,979.49">
        <lane id="wb_c.790_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1371.18,1027.89 1369.15,1022.89 1366.88,1017.14 1364.70,1011.37 1362.58,1005.55 1360.55,999.71 1358.60,993.85 1356.73,987.97 1355.51,984.03 1354.66,981.12"/>
        <lane id="wb_c.790_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1374.42,1026.56 1372.40,1021.59 1370.15,1015.88 1367.98,1010.15 1365.88,1004.38 1363.86,998.58 1361.93,992.77 1360.07,986.92 1358.86,983.02 1358.01,980.13"/>
        <lane id="wb_c.790_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1377.66,1025.24 1375.64,1020.29 1373.41,1014.62 1371.26,1008.93 1369.18,1003.20 1367.18,997.46 1365.25,991.69 1363.41,985.88 1362.22,982.00 1361.37,979.14"/>
        <lane id="wb_c.790_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1380.91,1023.92 1378.89,1018.99 1376.68,1013.36 1374.54,1007.71 1372.48,1002.03 1370.49,996.33 1368.58,990.61 1366.75,984.83 1365.57,980.99 1364.73,978.15"/>
    </edge>
    <edge id="wb_c.840" from="wb_c.840" to="wb_c.889" priority="10" spreadType="center" shape="1359.65,979.49 1358.82,976.65 1357.71,972.73 1356.12,966.83 1354.60,960.91 1353.16,954.97 1351.81,949.01 1350.53,943.04 1349.33,937.05 1348.28,931.45">
        <lane id="wb_c.840_0" index="0" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1354.57,980.82 1353.77,978.10 1352.65,974.12 1351.04,968.17 1349.51,962.18 1348.05,956.17 1346.68,950.14 1345.39,944.11 1344.18,938.05 1343.15,932.56"/>
        <lane id="wb_c.840_1" index="1" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1357.93,979.84 1357.14,977.13 1356.02,973.19 1354.43,967.28 1352.90,961.33 1351.46,955.37 1350.10,949.39 1348.82,943.40 1347.61,937.38 1346.59,931.92"/>
        <lane id="wb_c.840_2" index="2" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1361.29,978.86 1360.50,976.17 1359.40,972.27 1357.81,966.38 1356.30,960.49 1354.86,954.57 1353.52,948.63 1352.24,942.68 1351.05,936.72 1350.03,931.27"/>
        <lane id="wb_c.840_3" index="3" allow="passenger" speed="27.78" length="49.09" width="3.50" shape="1364.65,977.87 1363.87,975.20 1362.77,971.34 1361.20,965.49 1359.69,959.64 1358.27,953.77 1356.94,947.88 1355.67,941.97 1354.48,936.05 1353.47,930.63"/>
    </edge>
    <edge id="wb_c.889" from="wb_c.889" to="wb_c.939" priority="10" spreadType="center" shape="1348.28,931.45 1347.86,929.04 1347.17,925.02 1346.21,918.99 1345.34,912.94 1344.54,906.88 1343.82,900.81 1343.18,894.74 1342.63,888.65 1342.15,882.46">
        <lane id="wb_c.889_0" index="0" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1343.08,932.21 1342.69,929.93 1341.99,925.87 1341.02,919.78 1340.14,913.66 1339.33,907.53 1338.60,901.39 1337.95,895.25 1337.40,889.09 1336.93,883.01"/>
        <lane id="wb_c.889_1" index="1" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1346.53,931.61 1346.14,929.34 1345.44,925.30 1344.48,919.25 1343.61,913.18 1342.80,907.10 1342.08,901.00 1341.44,894.91 1340.89,888.80 1340.42,882.74"/>
        <lane id="wb_c.889_2" index="2" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1349.98,931.01 1349.58,928.74 1348.90,924.74 1347.94,918.73 1347.07,912.70 1346.28,906.66 1345.56,900.62 1344.92,894.57 1344.37,888.50 1343.91,882.47"/>
        <lane id="wb_c.889_3" index="3" allow="passenger" speed="27.78" length="49.10" width="3.50" shape="1353.43,930.40 1353.03,928.15 1352.35,924.17 1351.40,918.20 1350.54,912.22 1349.75,906.23 1349.04,900.23 1348.41,894.23 1347.86,888.21 1347.40,882.20"/>
    </edge>
    <edge id="wb_c.939" from="wb_c.939" to="wb_c.988" priority="10" spreadType="center" shape="1342.15,882.46 1341.76,876.46 1341.45,870.36 1341.29,866.29 1341.11,860.18 1341.04,856.11 1341.00,852.04 1341.00,833.09">
        <lane id="wb_c.939_0" index="0" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1336.90,882.65 1336.52,876.76 1336.21,870.60 1336.04,866.47 1335.86,860.31 1335.79,856.18 1335.75,852.07 1335.75,833.09"/>
        <lane id="wb_c.939_1" index="1" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1340.39,882.43 1340.01,876.56 1339.70,870.44 1339.54,866.35 1339.36,860.22 1339.29,856.13 1339.25,852.05 1339.25,833.09"/>
        <lane id="wb_c.939_2" index="2" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1343.89,882.20 1343.51,876.36 1343.20,870.28 1343.04,866.23 1342.86,860.14 1342.79,856.09 1342.75,852.03 1342.75,833.09"/>
        <lane id="wb_c.939_3" index="3" allow="passenger" speed="27.78" length="49.25" width="3.50" shape="1347.38,881.97 1347.00,876.16 1346.69,870.12 1346.54,866.11 1346.36,860.05 1346.29,856.04 1346.25,852.01 1346.25,833.09"/>
    </edge>
    <edge id="wb_c.988" from="wb_c.988" to="wb_c.1037" priority="10" spreadType="center">
        <lane id="wb_c.988_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1335.75,833.09 1335.75,783.69"/>
        <lane id="wb_c.988_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1339.25,833.09 1339.25,783.69"/>
        <lane id="wb_c.988_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1342.75,833.09 1342.75,783.69"/>
        <lane id="wb_c.988_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1346.25,833.09 1346.25,783.69"/>
    </edge>
    <edge id="wb_c.99" from="wb_c.99" to="wb_c.148" priority="10" spreadType="center">
        <lane id="wb_c.99_0" index="0" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1951.21,1314.25 1901.81,1314.25"/>
        <lane id="wb_c.99_1" index="1" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1951.21,1310.75 1901.81,1310.75"/>
        <lane id="wb_c.99_2" index="2" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1951.21,1307.25 1901.81,1307.25"/>
        <lane id="wb_c.99_3" index="3" allow="passenger" speed="27.78" length="49.40" width="3.50" shape="1951.21,1303.75 1901.81,1303.75"/>
    </edge>
    <edge id="wb_entry" from="n2" to="wb_entry.43" priority="5" spreadType="center" shape="2210.00,1370.00 2203.04,1369.66 2196.09,1368.70 2189.13,1367.16 2182.17,1365.11 2175.22,1362.60 2168.26,1359.71">
        <lane id="wb_entry_0" index="0" allow="passenger" speed="16.67" length="31.76" width="3.50" shape="2198.63,1369.05 2196.09,1368.70 2189.13,1367.16 2182.17,1365.11 2175.22,1362.60 2168.36,1359.75"/>
    </edge>
    <edge id="wb_entry.130" from="wb_entry.130" to="wb_on" priority="5" spreadType="center" shape="2091.74,1319.29 2084.78,1316.40 2077.83,1313.89 2070.87,1311.84 2063.91,1310.30 2056.96,1309.34 2050.00,1309.00">
        <lane id="wb_entry.130_0" index="0" allow="passenger" speed="16.67" length="0.20" width="3.50" shape="2093.74,1320.12 2093.55,1320.04"/>
    </edge>
    <edge id="wb_entry.43" from="wb_entry.43" to="wb_entry.87" priority="5" spreadType="center" shape="2168.26,1359.71 2161.30,1356.49 2154.35,1352.99 2147.39,1349.29 2140.44,1345.43 2130.00,1339.50">
        <lane id="wb_entry.43_0" index="0" allow="passenger" speed="16.67" length="43.18" width="3.50" shape="2168.16,1359.66 2161.30,1356.49 2154.35,1352.99 2147.39,1349.29 2140.44,1345.43 2130.00,1339.50"/>
    </edge>
    <edge id="wb_entry.87" from="wb_entry.87" to="wb_entry.130" priority="5" spreadType="center" shape="2130.00,1339.50 2119.56,1333.57 2112.61,1329.71 2105.65,1326.01 2098.70,1322.51 2091.74,1319.29">
        <lane id="wb_entry.87_0" index="0" allow="passenger" speed="16.67" length="43.18" width="3.50" shape="2130.00,1339.50 2119.56,1333.57 2112.61,1329.71 2105.65,1326.01 2098.70,1322.51 2091.84,1319.34"/>
    </edge>
    <edge id="wb_exit" from="wb_off" to="wb_exit.46" priority="5" spreadType="center" shape="2500.00,1309.00 2492.61,1309.34 2485.22,1310.30 2477.83,1311.84 2470.44,1313.89 2463.04,1316.40 2455.84,1319.22">
        <lane id="wb_exit_0" index="0" allow="passenger" speed="16.67" length="0.20" width="3.50" shape="2454.11,1320.14 2453.92,1320.20"/>
    </edge>
    <edge id="wb_exit.137" from="wb_exit.137" to="n1" priority="5" spreadType="center" shape="2374.16,1359.78 2366.96,1362.60 2359.56,1365.11 2352.17,1367.16 2344.78,1368.70 2337.39,1369.66 2330.00,1370.00">
        <lane id="wb_exit.137_0" index="0" allow="passenger" speed="16.67" length="34.07" width="3.50" shape="2374.05,1359.82 2366.96,1362.60 2359.56,1365.11 2352.17,1367.16 2344.78,1368.70 2341.38,1369.14"/>
    </edge>
    <edge id="wb_exit.46" from="wb_exit.46" to="wb_exit.91" priority="5" spreadType="center" shape="2455.84,1319.22 2448.26,1322.51 2440.87,1326.01 2433.48,1329.71 2426.09,1333.57 2415.00,1339.50">
        <lane id="wb_exit.46_0" index="0" allow="passenger" speed="16.67" length="45.50" width="3.50" shape="2455.73,1319.27 2448.26,1322.51 2440.87,1326.01 2433.48,1329.71 2426.09,1333.57 2415.00,1339.50"/>
    </edge>
    <edge id="wb_exit.91" from="wb_exit.91" to="wb_exit.137" priority="5" spreadType="center" shape="2415.00,1339.50 2403.91,1345.43 2396.52,1349.29 2389.13,1352.99 2381.74,1356.49 2374.16,1359.78">
        <lane id="wb_exit.91_0" index="0" allow="passenger" speed="16.67" length="45.50" width="3.50" shape="2415.00,1339.50 2403.91,1345.43 2396.52,1349.29 2389.13,1352.99 2381.74,1356.49 2374.27,1359.73"/>
    </edge>

    <junction id="eb0" type="dead_end" x="0.00" y="-9.00" incLanes="" intLanes="" shape="0.00,-2.00 0.00,-16.00"/>
    <junction id="eb1" type="dead_end" x="2700.00" y="1291.00" incLanes="eb_c.2864_0 eb_c.2864_1 eb_c.2864_2 eb_c.2864_3" intLanes="" shape="2700.00,1284.00 2700.00,1298.00"/>
    <junction id="eb_a.100" type="priority" x="100.00" y="-9.00" incLanes="eb_a.50_0 eb_a.50_1 eb_a.50_2 eb_a.50_3" intLanes=":eb_a.100_0_0 :eb_a.100_0_1 :eb_a.100_0_2 :eb_a.100_0_3" shape="100.00,-2.00 100.00,-16.00 100.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_a.150" type="priority" x="150.00" y="-9.00" incLanes="eb_a.100_0 eb_a.100_1 eb_a.100_2 eb_a.100_3" intLanes=":eb_a.150_0_0 :eb_a.150_0_1 :eb_a.150_0_2 :eb_a.150_0_3" shape="150.00,-2.00 150.00,-16.00 150.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_a.200" type="priority" x="200.00" y="-9.00" incLanes="eb_a.150_0 eb_a.150_1 eb_a.150_2 eb_a.150_3" intLanes=":eb_a.200_0_0 :eb_a.200_0_1 :eb_a.200_0_2 :eb_a.200_0_3" shape="200.00,-2.00 200.00,-16.00 200.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_a.50" type="priority" x="50.00" y="-9.00" incLanes="eb_a_0 eb_a_1 eb_a_2 eb_a_3" intLanes=":eb_a.50_0_0 :eb_a.50_0_1 :eb_a.50_0_2 :eb_a.50_0_3" shape="50.00,-2.00 50.00,-16.00 50.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.100" type="priority" x="350.00" y="-9.00" incLanes="eb_b.50_0 eb_b.50_1 eb_b.50_2 eb_b.50_3" intLanes=":eb_b.100_0_0 :eb_b.100_0_1 :eb_b.100_0_2 :eb_b.100_0_3" shape="350.00,-2.00 350.00,-16.00 350.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.150" type="priority" x="400.00" y="-9.00" incLanes="eb_b.100_0 eb_b.100_1 eb_b.100_2 eb_b.100_3" intLanes=":eb_b.150_0_0 :eb_b.150_0_1 :eb_b.150_0_2 :eb_b.150_0_3" shape="400.00,-2.00 400.00,-16.00 400.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.200" type="priority" x="450.00" y="-9.00" incLanes="eb_b.150_0 eb_b.150_1 eb_b.150_2 eb_b.150_3" intLanes=":eb_b.200_0_0 :eb_b.200_0_1 :eb_b.200_0_2 :eb_b.200_0_3" shape="450.00,-2.00 450.00,-16.00 450.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.250" type="priority" x="500.00" y="-9.00" incLanes="eb_b.200_0 eb_b.200_1 eb_b.200_2 eb_b.200_3" intLanes=":eb_b.250_0_0 :eb_b.250_0_1 :eb_b.250_0_2 :eb_b.250_0_3" shape="500.00,-2.00 500.00,-16.00 500.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.300" type="priority" x="550.00" y="-9.00" incLanes="eb_b.250_0 eb_b.250_1 eb_b.250_2 eb_b.250_3" intLanes=":eb_b.300_0_0 :eb_b.300_0_1 :eb_b.300_0_2 :eb_b.300_0_3" shape="550.00,-2.00 550.00,-16.00 550.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.350" type="priority" x="600.00" y="-9.00" incLanes="eb_b.300_0 eb_b.300_1 eb_b.300_2 eb_b.300_3" intLanes=":eb_b.350_0_0 :eb_b.350_0_1 :eb_b.350_0_2 :eb_b.350_0_3" shape="600.00,-2.00 600.00,-16.00 600.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.400" type="priority" x="650.00" y="-9.00" incLanes="eb_b.350_0 eb_b.350_1 eb_b.350_2 eb_b.350_3" intLanes=":eb_b.400_0_0 :eb_b.400_0_1 :eb_b.400_0_2 :eb_b.400_0_3" shape="650.00,-2.00 650.00,-16.00 650.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_b.50" type="priority" x="300.00" y="-9.00" incLanes="eb_b_0 eb_b_1 eb_b_2 eb_b_3" intLanes=":eb_b.50_0_0 :eb_b.50_0_1 :eb_b.50_0_2 :eb_b.50_0_3" shape="300.00,-2.00 300.00,-16.00 300.00,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1037" type="priority" x="1359.00" y="566.09" incLanes="eb_c.988_0 eb_c.988_1 eb_c.988_2 eb_c.988_3" intLanes=":eb_c.1037_0_0 :eb_c.1037_0_1 :eb_c.1037_0_2 :eb_c.1037_0_3" shape="1352.00,566.09 1366.00,566.09 1352.00,566.09" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1086" type="priority" x="1359.00" y="615.48" incLanes="eb_c.1037_0 eb_c.1037_1 eb_c.1037_2 eb_c.1037_3" intLanes=":eb_c.1086_0_0 :eb_c.1086_0_1 :eb_c.1086_0_2 :eb_c.1086_0_3" shape="1352.00,615.48 1366.00,615.48 1352.00,615.48" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1136" type="priority" x="1359.00" y="664.86" incLanes="eb_c.1086_0 eb_c.1086_1 eb_c.1086_2 eb_c.1086_3" intLanes=":eb_c.1136_0_0 :eb_c.1136_0_1 :eb_c.1136_0_2 :eb_c.1136_0_3" shape="1352.00,664.86 1366.00,664.86 1352.00,664.86" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1185" type="priority" x="1359.00" y="714.24" incLanes="eb_c.1136_0 eb_c.1136_1 eb_c.1136_2 eb_c.1136_3" intLanes=":eb_c.1185_0_0 :eb_c.1185_0_1 :eb_c.1185_0_2 :eb_c.1185_0_3" shape="1352.00,714.24 1366.00,714.24 1352.00,714.24" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1235" type="priority" x="1359.00" y="763.63" incLanes="eb_c.1185_0 eb_c.1185_1 eb_c.1185_2 eb_c.1185_3" intLanes=":eb_c.1235_0_0 :eb_c.1235_0_1 :eb_c.1235_0_2 :eb_c.1235_0_3" shape="1352.00,763.63 1366.00,763.63 1352.00,763.63" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1284" type="priority" x="1359.00" y="813.02" incLanes="eb_c.1235_0 eb_c.1235_1 eb_c.1235_2 eb_c.1235_3" intLanes=":eb_c.1284_0_0 :eb_c.1284_0_1 :eb_c.1284_0_2 :eb_c.1284_0_3" shape="1352.00,813.02 1366.00,813.02 1352.00,813.02" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1333" type="priority" x="1359.18" y="862.40" incLanes="eb_c.1284_0 eb_c.1284_1 eb_c.1284_2 eb_c.1284_3" intLanes=":eb_c.1333_0_0 :eb_c.1333_0_1 :eb_c.1333_0_2 :eb_c.1333_0_3" shape="1352.19,862.76 1366.18,862.33 1366.17,862.08 1352.18,862.42" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1383" type="priority" x="1363.32" y="911.58" incLanes="eb_c.1333_0 eb_c.1333_1 eb_c.1333_2 eb_c.1333_3" intLanes=":eb_c.1383_0_0 :eb_c.1383_0_1 :eb_c.1383_0_2 :eb_c.1383_0_3" shape="1356.41,912.73 1370.27,910.72 1370.23,910.48 1356.37,912.39" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1432" type="priority" x="1372.94" y="960.00" incLanes="eb_c.1383_0 eb_c.1383_1 eb_c.1383_2 eb_c.1383_3" intLanes=":eb_c.1432_0_0 :eb_c.1432_0_1 :eb_c.1432_0_2 :eb_c.1432_0_3" shape="1366.20,961.89 1379.76,958.40 1379.69,958.14 1366.12,961.57" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.148" type="priority" x="848.16" y="-9.00" incLanes="eb_c.99_0 eb_c.99_1 eb_c.99_2 eb_c.99_3" intLanes=":eb_c.148_0_0 :eb_c.148_0_1 :eb_c.148_0_2 :eb_c.148_0_3" shape="848.16,-2.00 848.16,-16.00 848.16,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1482" type="priority" x="1387.91" y="1007.03" incLanes="eb_c.1432_0 eb_c.1432_1 eb_c.1432_2 eb_c.1432_3" intLanes=":eb_c.1482_0_0 :eb_c.1482_0_1 :eb_c.1482_0_2 :eb_c.1482_0_3" shape="1381.43,1009.68 1394.50,1004.65 1394.41,1004.44 1381.30,1009.34" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1531" type="priority" x="1408.04" y="1052.10" incLanes="eb_c.1482_0 eb_c.1482_1 eb_c.1482_2 eb_c.1482_3" intLanes=":eb_c.1531_0_0 :eb_c.1531_0_1 :eb_c.1531_0_2 :eb_c.1531_0_3" shape="1401.89,1055.45 1414.33,1049.02 1414.20,1048.77 1401.74,1055.16" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1580" type="priority" x="1433.08" y="1094.64" incLanes="eb_c.1531_0 eb_c.1531_1 eb_c.1531_2 eb_c.1531_3" intLanes=":eb_c.1580_0_0 :eb_c.1580_0_1 :eb_c.1580_0_2 :eb_c.1580_0_3" shape="1427.35,1098.66 1438.98,1090.86 1438.83,1090.65 1427.16,1098.38" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1630" type="priority" x="1462.71" y="1134.11" incLanes="eb_c.1580_0 eb_c.1580_1 eb_c.1580_2 eb_c.1580_3" intLanes=":eb_c.1630_0_0 :eb_c.1630_0_1 :eb_c.1630_0_2 :eb_c.1630_0_3" shape="1457.47,1138.75 1468.14,1129.69 1467.98,1129.50 1457.25,1138.49" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1679" type="priority" x="1496.57" y="1170.02" incLanes="eb_c.1630_0 eb_c.1630_1 eb_c.1630_2 eb_c.1630_3" intLanes=":eb_c.1679_0_0 :eb_c.1679_0_1 :eb_c.1679_0_2 :eb_c.1679_0_3" shape="1491.90,1175.23 1501.46,1165.01 1501.31,1164.86 1491.62,1174.97" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1728" type="priority" x="1534.24" y="1201.92" incLanes="eb_c.1679_0 eb_c.1679_1 eb_c.1679_2 eb_c.1679_3" intLanes=":eb_c.1728_0_0 :eb_c.1728_0_1 :eb_c.1728_0_2 :eb_c.1728_0_3" shape="1530.15,1207.60 1538.57,1196.42 1538.34,1196.25 1529.90,1207.41" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1778" type="priority" x="1575.23" y="1229.42" incLanes="eb_c.1728_0 eb_c.1728_1 eb_c.1728_2 eb_c.1728_3" intLanes=":eb_c.1778_0_0 :eb_c.1778_0_1 :eb_c.1778_0_2 :eb_c.1778_0_3" shape="1571.81,1235.53 1578.91,1223.46 1578.70,1223.34 1571.50,1235.35" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1827" type="priority" x="1619.04" y="1252.16" incLanes="eb_c.1778_0 eb_c.1778_1 eb_c.1778_2 eb_c.1778_3" intLanes=":eb_c.1827_0_0 :eb_c.1827_0_1 :eb_c.1827_0_2 :eb_c.1827_0_3" shape="1616.32,1258.61 1622.04,1245.83 1621.79,1245.72 1616.02,1258.48" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1877" type="priority" x="1665.11" y="1269.86" incLanes="eb_c.1827_0 eb_c.1827_1 eb_c.1827_2 eb_c.1827_3" intLanes=":eb_c.1877_0_0 :eb_c.1877_0_1 :eb_c.1877_0_2 :eb_c.1877_0_3" shape="1663.15,1276.58 1667.35,1263.23 1667.14,1263.16 1662.80,1276.47" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1926" type="priority" x="1712.88" y="1282.31" incLanes="eb_c.1877_0 eb_c.1877_1 eb_c.1877_2 eb_c.1877_3" intLanes=":eb_c.1926_0_0 :eb_c.1926_0_1 :eb_c.1926_0_2 :eb_c.1926_0_3" shape="1711.67,1289.21 1714.38,1275.47 1714.15,1275.43 1711.32,1289.13" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.1975" type="priority" x="1761.73" y="1289.34" incLanes="eb_c.1926_0 eb_c.1926_1 eb_c.1926_2 eb_c.1926_3" intLanes=":eb_c.1975_0_0 :eb_c.1975_0_1 :eb_c.1975_0_2 :eb_c.1975_0_3" shape="1761.31,1296.33 1762.45,1282.38 1762.21,1282.36 1760.95,1296.30" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.198" type="priority" x="897.54" y="-9.00" incLanes="eb_c.148_0 eb_c.148_1 eb_c.148_2 eb_c.148_3" intLanes=":eb_c.198_0_0 :eb_c.198_0_1 :eb_c.198_0_2 :eb_c.198_0_3" shape="897.67,-2.00 897.71,-16.00 897.39,-16.00 897.39,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2025" type="priority" x="1811.07" y="1291.00" incLanes="eb_c.1975_0 eb_c.1975_1 eb_c.1975_2 eb_c.1975_3" intLanes=":eb_c.2025_0_0 :eb_c.2025_0_1 :eb_c.2025_0_2 :eb_c.2025_0_3" shape="1811.07,1298.00 1811.07,1284.00 1811.07,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2074" type="priority" x="1860.46" y="1291.00" incLanes="eb_c.2025_0 eb_c.2025_1 eb_c.2025_2 eb_c.2025_3" intLanes=":eb_c.2074_0_0 :eb_c.2074_0_1 :eb_c.2074_0_2 :eb_c.2074_0_3" shape="1860.46,1298.00 1860.46,1284.00 1860.46,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2124" type="priority" x="1909.84" y="1291.00" incLanes="eb_c.2074_0 eb_c.2074_1 eb_c.2074_2 eb_c.2074_3" intLanes=":eb_c.2124_0_0 :eb_c.2124_0_1 :eb_c.2124_0_2 :eb_c.2124_0_3" shape="1909.84,1298.00 1909.84,1284.00 1909.84,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2173" type="priority" x="1959.22" y="1291.00" incLanes="eb_c.2124_0 eb_c.2124_1 eb_c.2124_2 eb_c.2124_3" intLanes=":eb_c.2173_0_0 :eb_c.2173_0_1 :eb_c.2173_0_2 :eb_c.2173_0_3" shape="1959.22,1298.00 1959.22,1284.00 1959.22,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2222" type="priority" x="2008.61" y="1291.00" incLanes="eb_c.2173_0 eb_c.2173_1 eb_c.2173_2 eb_c.2173_3" intLanes=":eb_c.2222_0_0 :eb_c.2222_0_1 :eb_c.2222_0_2 :eb_c.2222_0_3" shape="2008.61,1298.00 2008.61,1284.00 2008.61,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2272" type="priority" x="2058.00" y="1291.00" incLanes="eb_c.2222_0 eb_c.2222_1 eb_c.2222_2 eb_c.2222_3" intLanes=":eb_c.2272_0_0 :eb_c.2272_0_1 :eb_c.2272_0_2 :eb_c.2272_0_3" shape="2058.00,1298.00 2058.00,1284.00 2058.00,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2321" type="priority" x="2107.38" y="1291.00" incLanes="eb_c.2272_0 eb_c.2272_1 eb_c.2272_2 eb_c.2272_3" intLanes=":eb_c.2321_0_0 :eb_c.2321_0_1 :eb_c.2321_0_2 :eb_c.2321_0_3" shape="2107.38,1298.00 2107.38,1284.00 2107.38,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2370" type="priority" x="2156.76" y="1291.00" incLanes="eb_c.2321_0 eb_c.2321_1 eb_c.2321_2 eb_c.2321_3" intLanes=":eb_c.2370_0_0 :eb_c.2370_0_1 :eb_c.2370_0_2 :eb_c.2370_0_3" shape="2156.76,1298.00 2156.76,1284.00 2156.76,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2420" type="priority" x="2206.15" y="1291.00" incLanes="eb_c.2370_0 eb_c.2370_1 eb_c.2370_2 eb_c.2370_3" intLanes=":eb_c.2420_0_0 :eb_c.2420_0_1 :eb_c.2420_0_2 :eb_c.2420_0_3" shape="2206.15,1298.00 2206.15,1284.00 2206.15,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2469" type="priority" x="2255.54" y="1291.00" incLanes="eb_c.2420_0 eb_c.2420_1 eb_c.2420_2 eb_c.2420_3" intLanes=":eb_c.2469_0_0 :eb_c.2469_0_1 :eb_c.2469_0_2 :eb_c.2469_0_3" shape="2255.54,1298.00 2255.54,1284.00 2255.54,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.247" type="priority" x="946.84" y="-6.60" incLanes="eb_c.198_0 eb_c.198_1 eb_c.198_2 eb_c.198_3" intLanes=":eb_c.247_0_0 :eb_c.247_0_1 :eb_c.247_0_2 :eb_c.247_0_3" shape="946.23,0.38 947.74,-13.54 947.36,-13.58 946.03,0.35" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2519" type="priority" x="2304.92" y="1291.00" incLanes="eb_c.2469_0 eb_c.2469_1 eb_c.2469_2 eb_c.2469_3" intLanes=":eb_c.2519_0_0 :eb_c.2519_0_1 :eb_c.2519_0_2 :eb_c.2519_0_3" shape="2304.92,1298.00 2304.92,1284.00 2304.92,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2568" type="priority" x="2354.30" y="1291.00" incLanes="eb_c.2519_0 eb_c.2519_1 eb_c.2519_2 eb_c.2519_3" intLanes=":eb_c.2568_0_0 :eb_c.2568_0_1 :eb_c.2568_0_2 :eb_c.2568_0_3" shape="2354.30,1298.00 2354.30,1284.00 2354.30,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2617" type="priority" x="2403.69" y="1291.00" incLanes="eb_c.2568_0 eb_c.2568_1 eb_c.2568_2 eb_c.2568_3" intLanes=":eb_c.2617_0_0 :eb_c.2617_0_1 :eb_c.2617_0_2 :eb_c.2617_0_3" shape="2403.69,1298.00 2403.69,1284.00 2403.69,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2667" type="priority" x="2453.07" y="1291.00" incLanes="eb_c.2617_0 eb_c.2617_1 eb_c.2617_2 eb_c.2617_3" intLanes=":eb_c.2667_0_0 :eb_c.2667_0_1 :eb_c.2667_0_2 :eb_c.2667_0_3" shape="2453.07,1298.00 2453.07,1284.00 2453.07,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2716" type="priority" x="2502.46" y="1291.00" incLanes="eb_c.2667_0 eb_c.2667_1 eb_c.2667_2 eb_c.2667_3" intLanes=":eb_c.2716_0_0 :eb_c.2716_0_1 :eb_c.2716_0_2 :eb_c.2716_0_3" shape="2502.46,1298.00 2502.46,1284.00 2502.46,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2766" type="priority" x="2551.84" y="1291.00" incLanes="eb_c.2716_0 eb_c.2716_1 eb_c.2716_2 eb_c.2716_3" intLanes=":eb_c.2766_0_0 :eb_c.2766_0_1 :eb_c.2766_0_2 :eb_c.2766_0_3" shape="2551.84,1298.00 2551.84,1284.00 2551.84,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2815" type="priority" x="2601.23" y="1291.00" incLanes="eb_c.2766_0 eb_c.2766_1 eb_c.2766_2 eb_c.2766_3" intLanes=":eb_c.2815_0_0 :eb_c.2815_0_1 :eb_c.2815_0_2 :eb_c.2815_0_3" shape="2601.23,1298.00 2601.23,1284.00 2601.23,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.2864" type="priority" x="2650.62" y="1291.00" incLanes="eb_c.2815_0 eb_c.2815_1 eb_c.2815_2 eb_c.2815_3" intLanes=":eb_c.2864_0_0 :eb_c.2864_0_1 :eb_c.2864_0_2 :eb_c.2864_0_3" shape="2650.62,1298.00 2650.62,1284.00 2650.62,1298.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.296" type="priority" x="995.60" y="1.07" incLanes="eb_c.247_0 eb_c.247_1 eb_c.247_2 eb_c.247_3" intLanes=":eb_c.296_0_0 :eb_c.296_0_1 :eb_c.296_0_2 :eb_c.296_0_3" shape="994.25,7.94 997.24,-5.74 996.90,-5.81 994.01,7.89" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.346" type="priority" x="1043.26" y="13.93" incLanes="eb_c.296_0 eb_c.296_1 eb_c.296_2 eb_c.296_3" intLanes=":eb_c.346_0_0 :eb_c.346_0_1 :eb_c.346_0_2 :eb_c.346_0_3" shape="1041.20,20.62 1045.61,7.33 1045.29,7.23 1040.94,20.54" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.395" type="priority" x="1089.26" y="31.84" incLanes="eb_c.346_0 eb_c.346_1 eb_c.346_2 eb_c.346_3" intLanes=":eb_c.395_0_0 :eb_c.395_0_1 :eb_c.395_0_2 :eb_c.395_0_3" shape="1086.52,38.28 1092.28,25.52 1091.97,25.39 1086.27,38.17" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.444" type="priority" x="1133.07" y="54.58" incLanes="eb_c.395_0 eb_c.395_1 eb_c.395_2 eb_c.395_3" intLanes=":eb_c.444_0_0 :eb_c.444_0_1 :eb_c.444_0_2 :eb_c.444_0_3" shape="1129.61,60.66 1136.79,48.65 1136.46,48.45 1129.43,60.56" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.49" type="priority" x="749.38" y="-9.00" incLanes="eb_c_0 eb_c_1 eb_c_2 eb_c_3" intLanes=":eb_c.49_0_0 :eb_c.49_0_1 :eb_c.49_0_2 :eb_c.49_0_3" shape="749.38,-2.00 749.38,-16.00 749.38,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.494" type="priority" x="1174.18" y="81.89" incLanes="eb_c.444_0 eb_c.444_1 eb_c.444_2 eb_c.444_3" intLanes=":eb_c.494_0_0 :eb_c.494_0_1 :eb_c.494_0_2 :eb_c.494_0_3" shape="1170.09,87.57 1178.51,76.39 1178.24,76.19 1169.88,87.41" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.543" type="priority" x="1212.13" y="113.46" incLanes="eb_c.494_0 eb_c.494_1 eb_c.494_2 eb_c.494_3" intLanes=":eb_c.543_0_0 :eb_c.543_0_1 :eb_c.543_0_2 :eb_c.543_0_3" shape="1207.45,118.67 1217.02,108.45 1216.76,108.21 1207.28,118.51" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.593" type="priority" x="1246.46" y="148.93" incLanes="eb_c.543_0 eb_c.543_1 eb_c.543_2 eb_c.543_3" intLanes=":eb_c.593_0_0 :eb_c.593_0_1 :eb_c.593_0_2 :eb_c.593_0_3" shape="1241.27,153.63 1251.84,144.45 1251.62,144.19 1241.11,153.44" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.642" type="priority" x="1276.79" y="187.87" incLanes="eb_c.593_0 eb_c.593_1 eb_c.593_2 eb_c.593_3" intLanes=":eb_c.642_0_0 :eb_c.642_0_1 :eb_c.642_0_2 :eb_c.642_0_3" shape="1271.10,191.94 1282.65,184.03 1282.42,183.71 1270.99,191.79" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.691" type="priority" x="1302.76" y="229.85" incLanes="eb_c.642_0 eb_c.642_1 eb_c.642_2 eb_c.642_3" intLanes=":eb_c.691_0_0 :eb_c.691_0_1 :eb_c.691_0_2 :eb_c.691_0_3" shape="1296.67,233.30 1308.99,226.66 1308.83,226.35 1296.55,233.09" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.741" type="priority" x="1324.07" y="274.38" incLanes="eb_c.691_0 eb_c.691_1 eb_c.691_2 eb_c.691_3" intLanes=":eb_c.741_0_0 :eb_c.741_0_1 :eb_c.741_0_2 :eb_c.741_0_3" shape="1317.65,277.18 1330.60,271.86 1330.47,271.55 1317.55,276.94" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.790" type="priority" x="1340.48" y="320.93" incLanes="eb_c.741_0 eb_c.741_1 eb_c.741_2 eb_c.741_3" intLanes=":eb_c.790_0_0 :eb_c.790_0_1 :eb_c.790_0_2 :eb_c.790_0_3" shape="1333.80,323.02 1347.25,319.13 1347.14,318.77 1333.73,322.80" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.840" type="priority" x="1351.79" y="368.98" incLanes="eb_c.790_0 eb_c.790_1 eb_c.790_2 eb_c.790_3" intLanes=":eb_c.840_0_0 :eb_c.840_0_1 :eb_c.840_0_2 :eb_c.840_0_3" shape="1344.92,370.32 1358.71,367.93 1358.65,367.56 1344.88,370.11" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.889" type="priority" x="1357.88" y="417.96" incLanes="eb_c.840_0 eb_c.840_1 eb_c.840_2 eb_c.840_3" intLanes=":eb_c.889_0_0 :eb_c.889_0_1 :eb_c.889_0_2 :eb_c.889_0_3" shape="1350.90,418.56 1364.88,417.66 1364.85,417.32 1350.89,418.30" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.938" type="priority" x="1359.00" y="467.32" incLanes="eb_c.889_0 eb_c.889_1 eb_c.889_2 eb_c.889_3" intLanes=":eb_c.938_0_0 :eb_c.938_0_1 :eb_c.938_0_2 :eb_c.938_0_3" shape="1352.00,467.32 1366.00,467.32 1352.00,467.32" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.988" type="priority" x="1359.00" y="516.70" incLanes="eb_c.938_0 eb_c.938_1 eb_c.938_2 eb_c.938_3" intLanes=":eb_c.988_0_0 :eb_c.988_0_1 :eb_c.988_0_2 :eb_c.988_0_3" shape="1352.00,516.70 1366.00,516.70 1352.00,516.70" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_c.99" type="priority" x="798.77" y="-9.00" incLanes="eb_c.49_0 eb_c.49_1 eb_c.49_2 eb_c.49_3" intLanes=":eb_c.99_0_0 :eb_c.99_0_1 :eb_c.99_0_2 :eb_c.99_0_3" shape="798.77,-2.00 798.77,-16.00 798.77,-2.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eb_entry.130" type="priority" x="658.26" y="-19.29" incLanes="eb_entry.87_0" intLanes=":eb_entry.130_0_0" shape="657.69,-17.63 659.03,-20.86 658.89,-20.92 657.42,-17.75" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eb_entry.43" type="priority" x="581.74" y="-59.71" incLanes="eb_entry_0" intLanes=":eb_entry.43_0_0" shape="581.11,-58.08 582.58,-61.25 582.31,-61.37 580.97,-58.14" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eb_entry.87" type="priority" x="620.00" y="-39.50" incLanes="eb_entry.43_0" intLanes=":eb_entry.87_0_0" shape="619.14,-37.98 620.87,-41.02 619.13,-37.98" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eb_exit.137" type="priority" x="375.84" y="-59.78" incLanes="eb_exit.91_0" intLanes=":eb_exit.137_0_0" shape="376.59,-58.19 375.31,-61.45 375.04,-61.34 376.43,-58.13" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eb_exit.46" type="priority" x="294.16" y="-19.22" incLanes="eb_exit_0" intLanes=":eb_exit.46_0_0" shape="294.96,-17.66 293.57,-20.87 293.41,-20.81 294.69,-17.55" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eb_exit.91" type="priority" x="335.00" y="-39.50" incLanes="eb_exit.46_0" intLanes=":eb_exit.91_0_0" shape="335.83,-37.96 334.17,-41.04 335.83,-37.96" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eb_off" type="priority" x="250.00" y="-9.00" incLanes="eb_a.200_0 eb_a.200_1 eb_a.200_2 eb_a.200_3" intLanes=":eb_off_0_0 :eb_off_1_0 :eb_off_1_1 :eb_off_1_2 :eb_off_1_3" shape="298.74,-2.00 298.74,-16.00 298.19,-18.92 297.98,-22.59 272.33,-16.00 272.33,-2.00" radius="8.00">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="eb_on" type="priority" x="700.00" y="-9.00" incLanes="eb_entry.130_0 eb_b.400_0 eb_b.400_1 eb_b.400_2 eb_b.400_3" intLanes=":eb_on_0_0 :eb_on_0_1 :eb_on_2_0 :eb_on_2_1 :eb_on_2_2 :eb_on_2_3" shape="679.48,-2.00 679.48,-16.00 654.46,-22.76 654.23,-19.07 653.62,-16.00 653.62,-2.00" radius="8.00">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="2330.00" y="1370.00" incLanes="-n13.100_0 wb_exit.137_0 -n12.80_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_4_0" shape="2326.50,1381.50 2333.50,1381.50 2333.60,1379.48 2333.89,1377.67 2334.38,1376.07 2335.07,1374.68 2335.96,1373.50 2337.04,1372.53 2338.32,1371.78 2339.79,1371.23 2341.46,1370.90 2341.30,1367.39 2337.91,1367.74 2335.18,1367.87 2332.90,1367.81 2330.89,1367.62 2328.98,1367.35 2326.97,1367.06 2324.67,1366.78 2321.91,1366.58 2318.50,1366.50 2318.50,1373.50 2321.66,1373.90 2322.94,1374.39 2324.03,1375.08 2324.92,1375.97 2325.61,1377.06 2326.10,1378.34 2326.40,1379.82" radius="8.00">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1001" cont="0"/>
        <request index="3" response="0110" foes="0110" cont="1"/>
    </junction>
    <junction id="n12.40" type="priority" x="2290.00" y="1370.00" incLanes="n12_0 -n12.40_0" intLanes=":n12.40_0_0 :n12.40_1_0" shape="2290.00,1373.50 2290.00,1366.50 2290.00,1373.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n12.80" type="priority" x="2250.00" y="1370.00" incLanes="n12.40_0 -n12_0" intLanes=":n12.80_0_0 :n12.80_1_0" shape="2250.00,1373.50 2250.00,1366.50 2250.00,1373.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n13.100" type="priority" x="2330.00" y="1470.00" incLanes="-n13_0 n13.50_0" intLanes=":n13.100_0_0 :n13.100_1_0" shape="2326.50,1470.00 2333.50,1470.00 2326.50,1470.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n13.50" type="priority" x="2330.00" y="1420.00" incLanes="-n13.50_0 n13_0" intLanes=":n13.50_0_0 :n13.50_1_0" shape="2326.50,1420.00 2333.50,1420.00 2326.50,1420.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="2210.00" y="1370.00" incLanes="-n24.100_0 n12.80_0" intLanes=":n2_0_0 :n2_1_0 :n2_2_0 :n2_3_0" shape="2206.50,1381.50 2213.50,1381.50 2213.90,1378.34 2214.39,1377.06 2215.08,1375.97 2215.97,1375.08 2217.06,1374.39 2218.34,1373.90 2219.82,1373.60 2221.50,1373.50 2221.50,1366.50 2218.09,1366.58 2215.33,1366.78 2213.04,1367.05 2211.03,1367.35 2209.11,1367.61 2207.11,1367.78 2204.83,1367.82 2202.10,1367.68 2198.72,1367.30 2198.55,1370.81 2201.69,1371.71 2202.96,1372.48 2204.04,1373.46 2204.93,1374.65 2205.62,1376.05 2206.11,1377.65 2206.40,1379.47" radius="8.00">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="n24.100" type="priority" x="2210.00" y="1470.00" incLanes="-n24_0 n24.50_0" intLanes=":n24.100_0_0 :n24.100_1_0" shape="2206.50,1470.00 2213.50,1470.00 2206.50,1470.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n24.50" type="priority" x="2210.00" y="1420.00" incLanes="-n24.50_0 n24_0" intLanes=":n24.50_0_0 :n24.50_1_0" shape="2206.50,1420.00 2213.50,1420.00 2206.50,1420.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="2330.00" y="1520.00" incLanes="n13.100_0 -n34.80_0" intLanes=":n3_0_0 :n3_1_0" shape="2333.50,1516.50 2326.50,1516.50 2326.50,1523.50 2329.27,1523.15 2330.39,1522.72 2331.34,1522.12 2332.12,1521.34 2332.72,1520.39 2333.15,1519.27 2333.41,1517.97" radius="8.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n34.40" type="priority" x="2290.00" y="1520.00" incLanes="n34_0 -n34.40_0" intLanes=":n34.40_0_0 :n34.40_1_0" shape="2290.00,1523.50 2290.00,1516.50 2290.00,1523.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n34.80" type="priority" x="2250.00" y="1520.00" incLanes="n34.40_0 -n34_0" intLanes=":n34.80_0_0 :n34.80_1_0" shape="2250.00,1523.50 2250.00,1516.50 2250.00,1523.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="2210.00" y="1520.00" incLanes="n34.80_0 n24.100_0" intLanes=":n4_0_0 :n4_1_0" shape="2213.50,1523.50 2213.50,1516.50 2206.50,1516.50 2206.85,1519.27 2207.28,1520.39 2207.88,1521.34 2208.66,1522.12 2209.61,1522.72 2210.73,1523.15 2212.03,1523.41" radius="8.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s1" type="priority" x="420.00" y="-70.00" incLanes="-s12.80_0 -s13.100_0 eb_exit.137_0" intLanes=":s1_4_0 :s1_1_0 :s1_2_0 :s1_3_0" shape="431.50,-66.50 431.50,-73.50 428.34,-73.90 427.06,-74.39 425.97,-75.08 425.08,-75.97 424.39,-77.06 423.90,-78.34 423.60,-79.82 423.50,-81.50 416.50,-81.50 416.40,-79.48 416.11,-77.67 415.62,-76.07 414.93,-74.68 414.04,-73.50 412.96,-72.53 411.68,-71.78 410.21,-71.23 408.54,-70.90 408.70,-67.39 412.09,-67.74 414.82,-67.87 417.10,-67.81 419.11,-67.62 421.02,-67.35 423.03,-67.06 425.33,-66.78 428.09,-66.58" radius="8.00">
        <request index="0" response="1100" foes="1100" cont="1"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="s12.40" type="priority" x="460.00" y="-70.00" incLanes="-s12.40_0 s12_0" intLanes=":s12.40_0_0 :s12.40_1_0" shape="460.00,-66.50 460.00,-73.50 460.00,-66.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s12.80" type="priority" x="500.00" y="-70.00" incLanes="-s12_0 s12.40_0" intLanes=":s12.80_0_0 :s12.80_1_0" shape="500.00,-66.50 500.00,-73.50 500.00,-66.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s13.100" type="priority" x="420.00" y="-170.00" incLanes="s13.50_0 -s13_0" intLanes=":s13.100_0_0 :s13.100_1_0" shape="416.50,-170.00 423.50,-170.00 416.50,-170.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s13.50" type="priority" x="420.00" y="-120.00" incLanes="s13_0 -s13.50_0" intLanes=":s13.50_0_0 :s13.50_1_0" shape="416.50,-120.00 423.50,-120.00 416.50,-120.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s2" type="priority" x="540.00" y="-70.00" incLanes="-s24.100_0 s12.80_0" intLanes=":s2_0_0 :s2_1_0 :s2_2_0 :s2_3_0" shape="551.28,-67.30 551.45,-70.81 548.31,-71.71 547.04,-72.48 545.96,-73.46 545.07,-74.65 544.38,-76.05 543.89,-77.65 543.60,-79.47 543.50,-81.50 536.50,-81.50 536.10,-78.34 535.61,-77.06 534.92,-75.97 534.03,-75.08 532.94,-74.39 531.66,-73.90 530.18,-73.60 528.50,-73.50 528.50,-66.50 531.91,-66.58 534.67,-66.78 536.96,-67.05 538.97,-67.35 540.89,-67.61 542.89,-67.78 545.17,-67.82 547.90,-67.68" radius="8.00">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="s24.100" type="priority" x="540.00" y="-170.00" incLanes="s24.50_0 -s24_0" intLanes=":s24.100_0_0 :s24.100_1_0" shape="536.50,-170.00 543.50,-170.00 536.50,-170.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s24.50" type="priority" x="540.00" y="-120.00" incLanes="s24_0 -s24.50_0" intLanes=":s24.50_0_0 :s24.50_1_0" shape="536.50,-120.00 543.50,-120.00 536.50,-120.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s3" type="priority" x="420.00" y="-220.00" incLanes="s13.100_0 -s34.80_0" intLanes=":s3_0_0 :s3_1_0" shape="416.50,-216.50 423.50,-216.50 423.50,-223.50 420.73,-223.15 419.61,-222.72 418.66,-222.12 417.88,-221.34 417.28,-220.39 416.85,-219.27 416.59,-217.97" radius="8.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s34.40" type="priority" x="460.00" y="-220.00" incLanes="-s34.40_0 s34_0" intLanes=":s34.40_0_0 :s34.40_1_0" shape="460.00,-216.50 460.00,-223.50 460.00,-216.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s34.80" type="priority" x="500.00" y="-220.00" incLanes="-s34_0 s34.40_0" intLanes=":s34.80_0_0 :s34.80_1_0" shape="500.00,-216.50 500.00,-223.50 500.00,-216.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s4" type="priority" x="540.00" y="-220.00" incLanes="s24.100_0 s34.80_0" intLanes=":s4_0_0 :s4_1_0" shape="536.50,-216.50 543.50,-216.50 543.15,-219.27 542.72,-220.39 542.12,-221.34 541.34,-222.12 540.39,-222.72 539.27,-223.15 537.97,-223.41 536.50,-223.50" radius="8.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="wb0" type="dead_end" x="2700.00" y="1309.00" incLanes="" intLanes="" shape="2700.00,1302.00 2700.00,1316.00"/>
    <junction id="wb1" type="dead_end" x="0.00" y="9.00" incLanes="wb_c.2914_0 wb_c.2914_1 wb_c.2914_2 wb_c.2914_3" intLanes="" shape="0.00,16.00 0.00,2.00"/>
    <junction id="wb_a.100" type="priority" x="2600.00" y="1309.00" incLanes="wb_a.50_0 wb_a.50_1 wb_a.50_2 wb_a.50_3" intLanes=":wb_a.100_0_0 :wb_a.100_0_1 :wb_a.100_0_2 :wb_a.100_0_3" shape="2600.00,1316.00 2600.00,1302.00 2600.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_a.150" type="priority" x="2550.00" y="1309.00" incLanes="wb_a.100_0 wb_a.100_1 wb_a.100_2 wb_a.100_3" intLanes=":wb_a.150_0_0 :wb_a.150_0_1 :wb_a.150_0_2 :wb_a.150_0_3" shape="2550.00,1316.00 2550.00,1302.00 2550.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_a.50" type="priority" x="2650.00" y="1309.00" incLanes="wb_a_0 wb_a_1 wb_a_2 wb_a_3" intLanes=":wb_a.50_0_0 :wb_a.50_0_1 :wb_a.50_0_2 :wb_a.50_0_3" shape="2650.00,1316.00 2650.00,1302.00 2650.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.100" type="priority" x="2400.00" y="1309.00" incLanes="wb_b.50_0 wb_b.50_1 wb_b.50_2 wb_b.50_3" intLanes=":wb_b.100_0_0 :wb_b.100_0_1 :wb_b.100_0_2 :wb_b.100_0_3" shape="2400.00,1316.00 2400.00,1302.00 2400.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.150" type="priority" x="2350.00" y="1309.00" incLanes="wb_b.100_0 wb_b.100_1 wb_b.100_2 wb_b.100_3" intLanes=":wb_b.150_0_0 :wb_b.150_0_1 :wb_b.150_0_2 :wb_b.150_0_3" shape="2350.00,1316.00 2350.00,1302.00 2350.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.200" type="priority" x="2300.00" y="1309.00" incLanes="wb_b.150_0 wb_b.150_1 wb_b.150_2 wb_b.150_3" intLanes=":wb_b.200_0_0 :wb_b.200_0_1 :wb_b.200_0_2 :wb_b.200_0_3" shape="2300.00,1316.00 2300.00,1302.00 2300.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.250" type="priority" x="2250.00" y="1309.00" incLanes="wb_b.200_0 wb_b.200_1 wb_b.200_2 wb_b.200_3" intLanes=":wb_b.250_0_0 :wb_b.250_0_1 :wb_b.250_0_2 :wb_b.250_0_3" shape="2250.00,1316.00 2250.00,1302.00 2250.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.300" type="priority" x="2200.00" y="1309.00" incLanes="wb_b.250_0 wb_b.250_1 wb_b.250_2 wb_b.250_3" intLanes=":wb_b.300_0_0 :wb_b.300_0_1 :wb_b.300_0_2 :wb_b.300_0_3" shape="2200.00,1316.00 2200.00,1302.00 2200.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.350" type="priority" x="2150.00" y="1309.00" incLanes="wb_b.300_0 wb_b.300_1 wb_b.300_2 wb_b.300_3" intLanes=":wb_b.350_0_0 :wb_b.350_0_1 :wb_b.350_0_2 :wb_b.350_0_3" shape="2150.00,1316.00 2150.00,1302.00 2150.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.400" type="priority" x="2100.00" y="1309.00" incLanes="wb_b.350_0 wb_b.350_1 wb_b.350_2 wb_b.350_3" intLanes=":wb_b.400_0_0 :wb_b.400_0_1 :wb_b.400_0_2 :wb_b.400_0_3" shape="2100.00,1316.00 2100.00,1302.00 2100.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_b.50" type="priority" x="2450.00" y="1309.00" incLanes="wb_b_0 wb_b_1 wb_b_2 wb_b_3" intLanes=":wb_b.50_0_0 :wb_b.50_0_1 :wb_b.50_0_2 :wb_b.50_0_3" shape="2450.00,1316.00 2450.00,1302.00 2450.00,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1037" type="priority" x="1341.00" y="783.69" incLanes="wb_c.988_0 wb_c.988_1 wb_c.988_2 wb_c.988_3" intLanes=":wb_c.1037_0_0 :wb_c.1037_0_1 :wb_c.1037_0_2 :wb_c.1037_0_3" shape="1334.00,783.69 1348.00,783.69 1334.00,783.69" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1087" type="priority" x="1341.00" y="734.30" incLanes="wb_c.1037_0 wb_c.1037_1 wb_c.1037_2 wb_c.1037_3" intLanes=":wb_c.1087_0_0 :wb_c.1087_0_1 :wb_c.1087_0_2 :wb_c.1087_0_3" shape="1334.00,734.30 1348.00,734.30 1334.00,734.30" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1136" type="priority" x="1341.00" y="684.90" incLanes="wb_c.1087_0 wb_c.1087_1 wb_c.1087_2 wb_c.1087_3" intLanes=":wb_c.1136_0_0 :wb_c.1136_0_1 :wb_c.1136_0_2 :wb_c.1136_0_3" shape="1334.00,684.90 1348.00,684.90 1334.00,684.90" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1185" type="priority" x="1341.00" y="635.51" incLanes="wb_c.1136_0 wb_c.1136_1 wb_c.1136_2 wb_c.1136_3" intLanes=":wb_c.1185_0_0 :wb_c.1185_0_1 :wb_c.1185_0_2 :wb_c.1185_0_3" shape="1334.00,635.51 1348.00,635.51 1334.00,635.51" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1235" type="priority" x="1341.00" y="586.11" incLanes="wb_c.1185_0 wb_c.1185_1 wb_c.1185_2 wb_c.1185_3" intLanes=":wb_c.1235_0_0 :wb_c.1235_0_1 :wb_c.1235_0_2 :wb_c.1235_0_3" shape="1334.00,586.11 1348.00,586.11 1334.00,586.11" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1284" type="priority" x="1341.00" y="536.72" incLanes="wb_c.1235_0 wb_c.1235_1 wb_c.1235_2 wb_c.1235_3" intLanes=":wb_c.1284_0_0 :wb_c.1284_0_1 :wb_c.1284_0_2 :wb_c.1284_0_3" shape="1334.00,536.72 1348.00,536.72 1334.00,536.72" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1334" type="priority" x="1341.00" y="487.32" incLanes="wb_c.1284_0 wb_c.1284_1 wb_c.1284_2 wb_c.1284_3" intLanes=":wb_c.1334_0_0 :wb_c.1334_0_1 :wb_c.1334_0_2 :wb_c.1334_0_3" shape="1334.00,487.32 1348.00,487.32 1334.00,487.32" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1383" type="priority" x="1340.83" y="437.93" incLanes="wb_c.1334_0 wb_c.1334_1 wb_c.1334_2 wb_c.1334_3" intLanes=":wb_c.1383_0_0 :wb_c.1383_0_1 :wb_c.1383_0_2 :wb_c.1383_0_3" shape="1333.84,438.24 1347.83,437.91 1347.82,437.57 1333.83,438.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1432" type="priority" x="1336.72" y="388.73" incLanes="wb_c.1383_0 wb_c.1383_1 wb_c.1383_2 wb_c.1383_3" intLanes=":wb_c.1432_0_0 :wb_c.1432_0_1 :wb_c.1432_0_2 :wb_c.1432_0_3" shape="1329.81,389.84 1343.67,387.92 1343.63,387.59 1329.77,389.57" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.148" type="priority" x="1901.81" y="1309.00" incLanes="wb_c.99_0 wb_c.99_1 wb_c.99_2 wb_c.99_3" intLanes=":wb_c.148_0_0 :wb_c.148_0_1 :wb_c.148_0_2 :wb_c.148_0_3" shape="1901.81,1316.00 1901.81,1302.00 1901.81,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1482" type="priority" x="1327.14" y="340.30" incLanes="wb_c.1432_0 wb_c.1432_1 wb_c.1432_2 wb_c.1432_3" intLanes=":wb_c.1482_0_0 :wb_c.1482_0_1 :wb_c.1482_0_2 :wb_c.1482_0_3" shape="1320.39,342.15 1333.96,338.74 1333.88,338.40 1320.33,341.91" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1531" type="priority" x="1312.20" y="293.25" incLanes="wb_c.1482_0 wb_c.1482_1 wb_c.1482_2 wb_c.1482_3" intLanes=":wb_c.1531_0_0 :wb_c.1531_0_1 :wb_c.1531_0_2 :wb_c.1531_0_3" shape="1305.70,295.84 1318.81,290.93 1318.67,290.58 1305.62,295.65" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1581" type="priority" x="1292.10" y="248.16" incLanes="wb_c.1531_0 wb_c.1531_1 wb_c.1531_2 wb_c.1531_3" intLanes=":wb_c.1581_0_0 :wb_c.1581_0_1 :wb_c.1581_0_2 :wb_c.1581_0_3" shape="1285.93,251.47 1298.40,245.11 1298.25,244.81 1285.82,251.25" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1630" type="priority" x="1267.08" y="205.59" incLanes="wb_c.1581_0 wb_c.1581_1 wb_c.1581_2 wb_c.1581_3" intLanes=":wb_c.1630_0_0 :wb_c.1630_0_1 :wb_c.1630_0_2 :wb_c.1630_0_3" shape="1261.32,209.57 1273.01,201.86 1272.80,201.56 1261.19,209.38" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1679" type="priority" x="1237.46" y="166.10" incLanes="wb_c.1630_0 wb_c.1630_1 wb_c.1630_2 wb_c.1630_3" intLanes=":wb_c.1679_0_0 :wb_c.1679_0_1 :wb_c.1679_0_2 :wb_c.1679_0_3" shape="1232.20,170.72 1242.92,161.71 1242.71,161.47 1232.02,170.50" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1729" type="priority" x="1203.61" y="130.16" incLanes="wb_c.1679_0 wb_c.1679_1 wb_c.1679_2 wb_c.1679_3" intLanes=":wb_c.1729_0_0 :wb_c.1729_0_1 :wb_c.1729_0_2 :wb_c.1729_0_3" shape="1198.89,135.33 1208.55,125.20 1208.32,124.98 1198.68,135.13" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1778" type="priority" x="1165.96" y="98.22" incLanes="wb_c.1729_0 wb_c.1729_1 wb_c.1729_2 wb_c.1729_3" intLanes=":wb_c.1778_0_0 :wb_c.1778_0_1 :wb_c.1778_0_2 :wb_c.1778_0_3" shape="1161.81,103.86 1170.34,92.76 1170.04,92.53 1161.64,103.73" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1828" type="priority" x="1124.97" y="70.70" incLanes="wb_c.1778_0 wb_c.1778_1 wb_c.1778_2 wb_c.1778_3" intLanes=":wb_c.1828_0_0 :wb_c.1828_0_1 :wb_c.1828_0_2 :wb_c.1828_0_3" shape="1121.50,76.78 1128.70,64.77 1128.40,64.60 1121.28,76.65" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1877" type="priority" x="1081.17" y="47.93" incLanes="wb_c.1828_0 wb_c.1828_1 wb_c.1828_2 wb_c.1828_3" intLanes=":wb_c.1877_0_0 :wb_c.1877_0_1 :wb_c.1877_0_2 :wb_c.1877_0_3" shape="1078.41,54.36 1084.20,41.62 1083.89,41.48 1078.18,54.26" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1926" type="priority" x="1035.09" y="30.20" incLanes="wb_c.1877_0 wb_c.1877_1 wb_c.1877_2 wb_c.1877_3" intLanes=":wb_c.1926_0_0 :wb_c.1926_0_1 :wb_c.1926_0_2 :wb_c.1926_0_3" shape="1033.05,36.90 1037.41,23.59 1037.07,23.48 1032.83,36.83" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.1976" type="priority" x="987.32" y="17.73" incLanes="wb_c.1926_0 wb_c.1926_1 wb_c.1926_2 wb_c.1926_3" intLanes=":wb_c.1976_0_0 :wb_c.1976_0_1 :wb_c.1976_0_2 :wb_c.1976_0_3" shape="986.04,24.61 988.89,10.91 988.53,10.83 985.82,24.57" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.198" type="priority" x="1852.42" y="1309.00" incLanes="wb_c.148_0 wb_c.148_1 wb_c.148_2 wb_c.148_3" intLanes=":wb_c.198_0_0 :wb_c.198_0_1 :wb_c.198_0_2 :wb_c.198_0_3" shape="1852.42,1316.00 1852.42,1302.00 1852.42,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2025" type="priority" x="938.46" y="10.68" incLanes="wb_c.1976_0 wb_c.1976_1 wb_c.1976_2 wb_c.1976_3" intLanes=":wb_c.2025_0_0 :wb_c.2025_0_1 :wb_c.2025_0_2 :wb_c.2025_0_3" shape="937.98,17.67 939.23,3.72 938.89,3.69 937.74,17.64" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2075" type="priority" x="889.12" y="9.00" incLanes="wb_c.2025_0 wb_c.2025_1 wb_c.2025_2 wb_c.2025_3" intLanes=":wb_c.2075_0_0 :wb_c.2075_0_1 :wb_c.2075_0_2 :wb_c.2075_0_3" shape="889.12,16.00 889.12,2.00 889.12,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2124" type="priority" x="839.72" y="9.00" incLanes="wb_c.2075_0 wb_c.2075_1 wb_c.2075_2 wb_c.2075_3" intLanes=":wb_c.2124_0_0 :wb_c.2124_0_1 :wb_c.2124_0_2 :wb_c.2124_0_3" shape="839.72,16.00 839.72,2.00 839.72,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2173" type="priority" x="790.32" y="9.00" incLanes="wb_c.2124_0 wb_c.2124_1 wb_c.2124_2 wb_c.2124_3" intLanes=":wb_c.2173_0_0 :wb_c.2173_0_1 :wb_c.2173_0_2 :wb_c.2173_0_3" shape="790.32,16.00 790.32,2.00 790.32,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2223" type="priority" x="740.93" y="9.00" incLanes="wb_c.2173_0 wb_c.2173_1 wb_c.2173_2 wb_c.2173_3" intLanes=":wb_c.2223_0_0 :wb_c.2223_0_1 :wb_c.2223_0_2 :wb_c.2223_0_3" shape="740.93,16.00 740.93,2.00 740.93,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2272" type="priority" x="691.53" y="9.00" incLanes="wb_c.2223_0 wb_c.2223_1 wb_c.2223_2 wb_c.2223_3" intLanes=":wb_c.2272_0_0 :wb_c.2272_0_1 :wb_c.2272_0_2 :wb_c.2272_0_3" shape="691.53,16.00 691.53,2.00 691.53,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2322" type="priority" x="642.14" y="9.00" incLanes="wb_c.2272_0 wb_c.2272_1 wb_c.2272_2 wb_c.2272_3" intLanes=":wb_c.2322_0_0 :wb_c.2322_0_1 :wb_c.2322_0_2 :wb_c.2322_0_3" shape="642.14,16.00 642.14,2.00 642.14,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2371" type="priority" x="592.74" y="9.00" incLanes="wb_c.2322_0 wb_c.2322_1 wb_c.2322_2 wb_c.2322_3" intLanes=":wb_c.2371_0_0 :wb_c.2371_0_1 :wb_c.2371_0_2 :wb_c.2371_0_3" shape="592.74,16.00 592.74,2.00 592.74,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2420" type="priority" x="543.35" y="9.00" incLanes="wb_c.2371_0 wb_c.2371_1 wb_c.2371_2 wb_c.2371_3" intLanes=":wb_c.2420_0_0 :wb_c.2420_0_1 :wb_c.2420_0_2 :wb_c.2420_0_3" shape="543.35,16.00 543.35,2.00 543.35,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.247" type="priority" x="1803.02" y="1309.00" incLanes="wb_c.198_0 wb_c.198_1 wb_c.198_2 wb_c.198_3" intLanes=":wb_c.247_0_0 :wb_c.247_0_1 :wb_c.247_0_2 :wb_c.247_0_3" shape="1803.17,1316.00 1803.17,1302.00 1802.89,1302.00 1802.85,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2470" type="priority" x="493.95" y="9.00" incLanes="wb_c.2420_0 wb_c.2420_1 wb_c.2420_2 wb_c.2420_3" intLanes=":wb_c.2470_0_0 :wb_c.2470_0_1 :wb_c.2470_0_2 :wb_c.2470_0_3" shape="493.95,16.00 493.95,2.00 493.95,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2519" type="priority" x="444.56" y="9.00" incLanes="wb_c.2470_0 wb_c.2470_1 wb_c.2470_2 wb_c.2470_3" intLanes=":wb_c.2519_0_0 :wb_c.2519_0_1 :wb_c.2519_0_2 :wb_c.2519_0_3" shape="444.56,16.00 444.56,2.00 444.56,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2569" type="priority" x="395.16" y="9.00" incLanes="wb_c.2519_0 wb_c.2519_1 wb_c.2519_2 wb_c.2519_3" intLanes=":wb_c.2569_0_0 :wb_c.2569_0_1 :wb_c.2569_0_2 :wb_c.2569_0_3" shape="395.16,16.00 395.16,2.00 395.16,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2618" type="priority" x="345.77" y="9.00" incLanes="wb_c.2569_0 wb_c.2569_1 wb_c.2569_2 wb_c.2569_3" intLanes=":wb_c.2618_0_0 :wb_c.2618_0_1 :wb_c.2618_0_2 :wb_c.2618_0_3" shape="345.77,16.00 345.77,2.00 345.77,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2667" type="priority" x="296.37" y="9.00" incLanes="wb_c.2618_0 wb_c.2618_1 wb_c.2618_2 wb_c.2618_3" intLanes=":wb_c.2667_0_0 :wb_c.2667_0_1 :wb_c.2667_0_2 :wb_c.2667_0_3" shape="296.37,16.00 296.37,2.00 296.37,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2717" type="priority" x="246.98" y="9.00" incLanes="wb_c.2667_0 wb_c.2667_1 wb_c.2667_2 wb_c.2667_3" intLanes=":wb_c.2717_0_0 :wb_c.2717_0_1 :wb_c.2717_0_2 :wb_c.2717_0_3" shape="246.98,16.00 246.98,2.00 246.98,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2766" type="priority" x="197.58" y="9.00" incLanes="wb_c.2717_0 wb_c.2717_1 wb_c.2717_2 wb_c.2717_3" intLanes=":wb_c.2766_0_0 :wb_c.2766_0_1 :wb_c.2766_0_2 :wb_c.2766_0_3" shape="197.58,16.00 197.58,2.00 197.58,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2816" type="priority" x="148.19" y="9.00" incLanes="wb_c.2766_0 wb_c.2766_1 wb_c.2766_2 wb_c.2766_3" intLanes=":wb_c.2816_0_0 :wb_c.2816_0_1 :wb_c.2816_0_2 :wb_c.2816_0_3" shape="148.19,16.00 148.19,2.00 148.19,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2865" type="priority" x="98.79" y="9.00" incLanes="wb_c.2816_0 wb_c.2816_1 wb_c.2816_2 wb_c.2816_3" intLanes=":wb_c.2865_0_0 :wb_c.2865_0_1 :wb_c.2865_0_2 :wb_c.2865_0_3" shape="98.79,16.00 98.79,2.00 98.79,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.2914" type="priority" x="49.40" y="9.00" incLanes="wb_c.2865_0 wb_c.2865_1 wb_c.2865_2 wb_c.2865_3" intLanes=":wb_c.2914_0_0 :wb_c.2914_0_1 :wb_c.2914_0_2 :wb_c.2914_0_3" shape="49.40,16.00 49.40,2.00 49.40,16.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.296" type="priority" x="1753.71" y="1306.66" incLanes="wb_c.247_0 wb_c.247_1 wb_c.247_2 wb_c.247_3" intLanes=":wb_c.296_0_0 :wb_c.296_0_1 :wb_c.296_0_2 :wb_c.296_0_3" shape="1753.20,1313.64 1754.52,1299.70 1754.29,1299.68 1752.84,1313.61" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.346" type="priority" x="1704.93" y="1299.05" incLanes="wb_c.296_0 wb_c.296_1 wb_c.296_2 wb_c.296_3" intLanes=":wb_c.346_0_0 :wb_c.346_0_1 :wb_c.346_0_2 :wb_c.346_0_3" shape="1703.67,1305.94 1706.47,1292.22 1706.29,1292.18 1703.29,1305.86" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.395" type="priority" x="1657.25" y="1286.24" incLanes="wb_c.346_0 wb_c.346_1 wb_c.346_2 wb_c.346_3" intLanes=":wb_c.395_0_0 :wb_c.395_0_1 :wb_c.395_0_2 :wb_c.395_0_3" shape="1655.23,1292.94 1659.56,1279.63 1659.33,1279.55 1654.89,1292.83" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.445" type="priority" x="1611.22" y="1268.38" incLanes="wb_c.395_0 wb_c.395_1 wb_c.395_2 wb_c.395_3" intLanes=":wb_c.445_0_0 :wb_c.445_0_1 :wb_c.445_0_2 :wb_c.445_0_3" shape="1608.49,1274.83 1614.22,1262.06 1613.97,1261.94 1608.20,1274.70" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.49" type="priority" x="2000.60" y="1309.00" incLanes="wb_c_0 wb_c_1 wb_c_2 wb_c_3" intLanes=":wb_c.49_0_0 :wb_c.49_0_1 :wb_c.49_0_2 :wb_c.49_0_3" shape="2000.60,1316.00 2000.60,1302.00 2000.60,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.494" type="priority" x="1567.37" y="1245.68" incLanes="wb_c.445_0 wb_c.445_1 wb_c.445_2 wb_c.445_3" intLanes=":wb_c.494_0_0 :wb_c.494_0_1 :wb_c.494_0_2 :wb_c.494_0_3" shape="1563.99,1251.81 1571.01,1239.70 1570.79,1239.57 1563.69,1251.64" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.543" type="priority" x="1526.22" y="1218.41" incLanes="wb_c.494_0 wb_c.494_1 wb_c.494_2 wb_c.494_3" intLanes=":wb_c.543_0_0 :wb_c.543_0_1 :wb_c.543_0_2 :wb_c.543_0_3" shape="1522.20,1224.14 1530.48,1212.85 1530.32,1212.73 1521.89,1223.91" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.593" type="priority" x="1488.23" y="1186.87" incLanes="wb_c.543_0 wb_c.543_1 wb_c.543_2 wb_c.543_3" intLanes=":wb_c.593_0_0 :wb_c.593_0_1 :wb_c.593_0_2 :wb_c.593_0_3" shape="1483.59,1192.12 1493.08,1181.82 1492.90,1181.66 1483.34,1191.88" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.642" type="priority" x="1453.85" y="1151.44" incLanes="wb_c.593_0 wb_c.593_1 wb_c.593_2 wb_c.593_3" intLanes=":wb_c.642_0_0 :wb_c.642_0_1 :wb_c.642_0_2 :wb_c.642_0_3" shape="1448.69,1156.18 1459.20,1146.92 1459.05,1146.76 1448.45,1155.90" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.692" type="priority" x="1423.48" y="1112.51" incLanes="wb_c.642_0 wb_c.642_1 wb_c.642_2 wb_c.642_3" intLanes=":wb_c.692_0_0 :wb_c.692_0_1 :wb_c.692_0_2 :wb_c.692_0_3" shape="1417.85,1116.67 1429.28,1108.59 1429.14,1108.39 1417.65,1116.38" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.741" type="priority" x="1397.46" y="1070.55" incLanes="wb_c.692_0 wb_c.692_1 wb_c.692_2 wb_c.692_3" intLanes=":wb_c.741_0_0 :wb_c.741_0_1 :wb_c.741_0_2 :wb_c.741_0_3" shape="1391.41,1074.08 1403.65,1067.27 1403.55,1067.10 1391.23,1073.75" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.790" type="priority" x="1376.10" y="1026.04" incLanes="wb_c.741_0 wb_c.741_1 wb_c.741_2 wb_c.741_3" intLanes=":wb_c.790_0_0 :wb_c.790_0_1 :wb_c.790_0_2 :wb_c.790_0_3" shape="1369.70,1028.89 1382.61,1023.47 1382.53,1023.26 1369.56,1028.55" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.840" type="priority" x="1359.65" y="979.49" incLanes="wb_c.790_0 wb_c.790_1 wb_c.790_2 wb_c.790_3" intLanes=":wb_c.840_0_0 :wb_c.840_0_1 :wb_c.840_0_2 :wb_c.840_0_3" shape="1352.98,981.61 1366.41,977.66 1366.33,977.38 1352.89,981.31" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.889" type="priority" x="1348.28" y="931.45" incLanes="wb_c.840_0 wb_c.840_1 wb_c.840_2 wb_c.840_3" intLanes=":wb_c.889_0_0 :wb_c.889_0_1 :wb_c.889_0_2 :wb_c.889_0_3" shape="1341.43,932.88 1355.19,930.30 1355.15,930.10 1341.36,932.51" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.939" type="priority" x="1342.15" y="882.46" incLanes="wb_c.889_0 wb_c.889_1 wb_c.889_2 wb_c.889_3" intLanes=":wb_c.939_0_0 :wb_c.939_0_1 :wb_c.939_0_2 :wb_c.939_0_3" shape="1335.18,883.15 1349.14,882.06 1349.13,881.86 1335.16,882.77" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.988" type="priority" x="1341.00" y="833.09" incLanes="wb_c.939_0 wb_c.939_1 wb_c.939_2 wb_c.939_3" intLanes=":wb_c.988_0_0 :wb_c.988_0_1 :wb_c.988_0_2 :wb_c.988_0_3" shape="1334.00,833.09 1348.00,833.09 1334.00,833.09" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_c.99" type="priority" x="1951.21" y="1309.00" incLanes="wb_c.49_0 wb_c.49_1 wb_c.49_2 wb_c.49_3" intLanes=":wb_c.99_0_0 :wb_c.99_0_1 :wb_c.99_0_2 :wb_c.99_0_3" shape="1951.21,1316.00 1951.21,1302.00 1951.21,1316.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wb_entry.130" type="priority" x="2091.74" y="1319.29" incLanes="wb_entry.87_0" intLanes=":wb_entry.130_0_0" shape="2091.11,1320.92 2092.58,1317.75 2092.31,1317.63 2090.97,1320.86" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wb_entry.43" type="priority" x="2168.26" y="1359.71" incLanes="wb_entry_0" intLanes=":wb_entry.43_0_0" shape="2167.69,1361.37 2169.03,1358.14 2168.89,1358.08 2167.42,1361.25" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wb_entry.87" type="priority" x="2130.00" y="1339.50" incLanes="wb_entry.43_0" intLanes=":wb_entry.87_0_0" shape="2129.14,1341.02 2130.86,1337.98 2129.14,1341.02" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wb_exit.137" type="priority" x="2374.16" y="1359.78" incLanes="wb_exit.91_0" intLanes=":wb_exit.137_0_0" shape="2374.96,1361.34 2373.57,1358.13 2373.41,1358.19 2374.69,1361.45" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wb_exit.46" type="priority" x="2455.84" y="1319.22" incLanes="wb_exit_0" intLanes=":wb_exit.46_0_0" shape="2456.59,1320.81 2455.31,1317.55 2455.04,1317.66 2456.43,1320.87" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wb_exit.91" type="priority" x="2415.00" y="1339.50" incLanes="wb_exit.46_0" intLanes=":wb_exit.91_0_0" shape="2415.83,1341.04 2414.17,1337.96 2415.83,1341.04" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wb_off" type="priority" x="2500.00" y="1309.00" incLanes="wb_a.150_0 wb_a.150_1 wb_a.150_2 wb_a.150_3" intLanes=":wb_off_0_0 :wb_off_1_0 :wb_off_1_1 :wb_off_1_2 :wb_off_1_3" shape="2477.67,1316.00 2477.67,1302.00 2451.26,1302.00 2451.26,1316.00 2451.81,1318.92 2452.02,1322.59" radius="8.00">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="wb_on" type="priority" x="2050.00" y="1309.00" incLanes="wb_entry.130_0 wb_b.400_0 wb_b.400_1 wb_b.400_2 wb_b.400_3" intLanes=":wb_on_0_0 :wb_on_0_1 :wb_on_2_0 :wb_on_2_1 :wb_on_2_2 :wb_on_2_3" shape="2095.54,1322.76 2095.77,1319.07 2096.38,1316.00 2096.38,1302.00 2070.52,1302.00 2070.52,1316.00" radius="8.00">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000011" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>

    <junction id=":n1_4_0" type="internal" x="2322.68" y="1368.85" incLanes=":n1_3_0 wb_exit.137_0" intLanes=":n1_1_0 :n1_2_0"/>
    <junction id=":s1_4_0" type="internal" x="427.32" y="-68.85" incLanes=":s1_0_0 eb_exit.137_0" intLanes=":s1_2_0 :s1_3_0"/>

    <connection from="-n12" to="-n12.40" fromLane="0" toLane="0" via=":n12.80_1_0" dir="s" state="M"/>
    <connection from="-n12.40" to="-n12.80" fromLane="0" toLane="0" via=":n12.40_1_0" dir="s" state="M"/>
    <connection from="-n12.80" to="n13" fromLane="0" toLane="0" via=":n1_3_0" dir="l" state="m"/>
    <connection from="-n13" to="-n13.50" fromLane="0" toLane="0" via=":n13.100_0_0" dir="s" state="M"/>
    <connection from="-n13.100" to="n12" fromLane="0" toLane="0" via=":n1_0_0" dir="r" state="m"/>
    <connection from="-n13.50" to="-n13.100" fromLane="0" toLane="0" via=":n13.50_0_0" dir="s" state="M"/>
    <connection from="-n24" to="-n24.50" fromLane="0" toLane="0" via=":n24.100_0_0" dir="s" state="M"/>
    <connection from="-n24.100" to="wb_entry" fromLane="0" toLane="0" via=":n2_0_0" dir="r" state="M"/>
    <connection from="-n24.100" to="-n12" fromLane="0" toLane="0" via=":n2_1_0" dir="l" state="M"/>
    <connection from="-n24.50" to="-n24.100" fromLane="0" toLane="0" via=":n24.50_0_0" dir="s" state="M"/>
    <connection from="-n34" to="-n34.40" fromLane="0" toLane="0" via=":n34.80_1_0" dir="s" state="M"/>
    <connection from="-n34.40" to="-n34.80" fromLane="0" toLane="0" via=":n34.40_1_0" dir="s" state="M"/>
    <connection from="-n34.80" to="-n13" fromLane="0" toLane="0" via=":n3_1_0" dir="r" state="M"/>
    <connection from="-s12" to="-s12.40" fromLane="0" toLane="0" via=":s12.80_0_0" dir="s" state="M"/>
    <connection from="-s12.40" to="-s12.80" fromLane="0" toLane="0" via=":s12.40_0_0" dir="s" state="M"/>
    <connection from="-s12.80" to="s13" fromLane="0" toLane="0" via=":s1_0_0" dir="l" state="m"/>
    <connection from="-s13" to="-s13.50" fromLane="0" toLane="0" via=":s13.100_1_0" dir="s" state="M"/>
    <connection from="-s13.100" to="s12" fromLane="0" toLane="0" via=":s1_1_0" dir="r" state="m"/>
    <connection from="-s13.50" to="-s13.100" fromLane="0" toLane="0" via=":s13.50_1_0" dir="s" state="M"/>
    <connection from="-s24" to="-s24.50" fromLane="0" toLane="0" via=":s24.100_1_0" dir="s" state="M"/>
    <connection from="-s24.100" to="eb_entry" fromLane="0" toLane="0" via=":s2_0_0" dir="r" state="M"/>
    <connection from="-s24.100" to="-s12" fromLane="0" toLane="0" via=":s2_1_0" dir="l" state="M"/>
    <connection from="-s24.50" to="-s24.100" fromLane="0" toLane="0" via=":s24.50_1_0" dir="s" state="M"/>
    <connection from="-s34" to="-s34.40" fromLane="0" toLane="0" via=":s34.80_0_0" dir="s" state="M"/>
    <connection from="-s34.40" to="-s34.80" fromLane="0" toLane="0" via=":s34.40_0_0" dir="s" state="M"/>
    <connection from="-s34.80" to="-s13" fromLane="0" toLane="0" via=":s3_1_0" dir="r" state="M"/>
    <connection from="eb_a" to="eb_a.50" fromLane="0" toLane="0" via=":eb_a.50_0_0" dir="s" state="M"/>
    <connection from="eb_a" to="eb_a.50" fromLane="1" toLane="1" via=":eb_a.50_0_1" dir="s" state="M"/>
    <connection from="eb_a" to="eb_a.50" fromLane="2" toLane="2" via=":eb_a.50_0_2" dir="s" state="M"/>
    <connection from="eb_a" to="eb_a.50" fromLane="3" toLane="3" via=":eb_a.50_0_3" dir="s" state="M"/>
    <connection from="eb_a.100" to="eb_a.150" fromLane="0" toLane="0" via=":eb_a.150_0_0" dir="s" state="M"/>
    <connection from="eb_a.100" to="eb_a.150" fromLane="1" toLane="1" via=":eb_a.150_0_1" dir="s" state="M"/>
    <connection from="eb_a.100" to="eb_a.150" fromLane="2" toLane="2" via=":eb_a.150_0_2" dir="s" state="M"/>
    <connection from="eb_a.100" to="eb_a.150" fromLane="3" toLane="3" via=":eb_a.150_0_3" dir="s" state="M"/>
    <connection from="eb_a.150" to="eb_a.200" fromLane="0" toLane="0" via=":eb_a.200_0_0" dir="s" state="M"/>
    <connection from="eb_a.150" to="eb_a.200" fromLane="1" toLane="1" via=":eb_a.200_0_1" dir="s" state="M"/>
    <connection from="eb_a.150" to="eb_a.200" fromLane="2" toLane="2" via=":eb_a.200_0_2" dir="s" state="M"/>
    <connection from="eb_a.150" to="eb_a.200" fromLane="3" toLane="3" via=":eb_a.200_0_3" dir="s" state="M"/>
    <connection from="eb_a.200" to="eb_exit" fromLane="0" toLane="0" via=":eb_off_0_0" dir="s" state="M"/>
    <connection from="eb_a.200" to="eb_b" fromLane="0" toLane="0" via=":eb_off_1_0" dir="s" state="M"/>
    <connection from="eb_a.200" to="eb_b" fromLane="1" toLane="1" via=":eb_off_1_1" dir="s" state="M"/>
    <connection from="eb_a.200" to="eb_b" fromLane="2" toLane="2" via=":eb_off_1_2" dir="s" state="M"/>
    <connection from="eb_a.200" to="eb_b" fromLane="3" toLane="3" via=":eb_off_1_3" dir="s" state="M"/>
    <connection from="eb_a.50" to="eb_a.100" fromLane="0" toLane="0" via=":eb_a.100_0_0" dir="s" state="M"/>
    <connection from="eb_a.50" to="eb_a.100" fromLane="1" toLane="1" via=":eb_a.100_0_1" dir="s" state="M"/>
    <connection from="eb_a.50" to="eb_a.100" fromLane="2" toLane="2" via=":eb_a.100_0_2" dir="s" state="M"/>
    <connection from="eb_a.50" to="eb_a.100" fromLane="3" toLane="3" via=":eb_a.100_0_3" dir="s" state="M"/>
    <connection from="eb_b" to="eb_b.50" fromLane="0" toLane="0" via=":eb_b.50_0_0" dir="s" state="M"/>
    <connection from="eb_b" to="eb_b.50" fromLane="1" toLane="1" via=":eb_b.50_0_1" dir="s" state="M"/>
    <connection from="eb_b" to="eb_b.50" fromLane="2" toLane="2" via=":eb_b.50_0_2" dir="s" state="M"/>
    <connection from="eb_b" to="eb_b.50" fromLane="3" toLane="3" via=":eb_b.50_0_3" dir="s" state="M"/>
    <connection from="eb_b.100" to="eb_b.150" fromLane="0" toLane="0" via=":eb_b.150_0_0" dir="s" state="M"/>
    <connection from="eb_b.100" to="eb_b.150" fromLane="1" toLane="1" via=":eb_b.150_0_1" dir="s" state="M"/>
    <connection from="eb_b.100" to="eb_b.150" fromLane="2" toLane="2" via=":eb_b.150_0_2" dir="s" state="M"/>
    <connection from="eb_b.100" to="eb_b.150" fromLane="3" toLane="3" via=":eb_b.150_0_3" dir="s" state="M"/>
    <connection from="eb_b.150" to="eb_b.200" fromLane="0" toLane="0" via=":eb_b.200_0_0" dir="s" state="M"/>
    <connection from="eb_b.150" to="eb_b.200" fromLane="1" toLane="1" via=":eb_b.200_0_1" dir="s" state="M"/>
    <connection from="eb_b.150" to="eb_b.200" fromLane="2" toLane="2" via=":eb_b.200_0_2" dir="s" state="M"/>
    <connection from="eb_b.150" to="eb_b.200" fromLane="3" toLane="3" via=":eb_b.200_0_3" dir="s" state="M"/>
    <connection from="eb_b.200" to="eb_b.250" fromLane="0" toLane="0" via=":eb_b.250_0_0" dir="s" state="M"/>
    <connection from="eb_b.200" to="eb_b.250" fromLane="1" toLane="1" via=":eb_b.250_0_1" dir="s" state="M"/>
    <connection from="eb_b.200" to="eb_b.250" fromLane="2" toLane="2" via=":eb_b.250_0_2" dir="s" state="M"/>
    <connection from="eb_b.200" to="eb_b.250" fromLane="3" toLane="3" via=":eb_b.250_0_3" dir="s" state="M"/>
    <connection from="eb_b.250" to="eb_b.300" fromLane="0" toLane="0" via=":eb_b.300_0_0" dir="s" state="M"/>
    <connection from="eb_b.250" to="eb_b.300" fromLane="1" toLane="1" via=":eb_b.300_0_1" dir="s" state="M"/>
    <connection from="eb_b.250" to="eb_b.300" fromLane="2" toLane="2" via=":eb_b.300_0_2" dir="s" state="M"/>
    <connection from="eb_b.250" to="eb_b.300" fromLane="3" toLane="3" via=":eb_b.300_0_3" dir="s" state="M"/>
    <connection from="eb_b.300" to="eb_b.350" fromLane="0" toLane="0" via=":eb_b.350_0_0" dir="s" state="M"/>
    <connection from="eb_b.300" to="eb_b.350" fromLane="1" toLane="1" via=":eb_b.350_0_1" dir="s" state="M"/>
    <connection from="eb_b.300" to="eb_b.350" fromLane="2" toLane="2" via=":eb_b.350_0_2" dir="s" state="M"/>
    <connection from="eb_b.300" to="eb_b.350" fromLane="3" toLane="3" via=":eb_b.350_0_3" dir="s" state="M"/>
    <connection from="eb_b.350" to="eb_b.400" fromLane="0" toLane="0" via=":eb_b.400_0_0" dir="s" state="M"/>
    <connection from="eb_b.350" to="eb_b.400" fromLane="1" toLane="1" via=":eb_b.400_0_1" dir="s" state="M"/>
    <connection from="eb_b.350" to="eb_b.400" fromLane="2" toLane="2" via=":eb_b.400_0_2" dir="s" state="M"/>
    <connection from="eb_b.350" to="eb_b.400" fromLane="3" toLane="3" via=":eb_b.400_0_3" dir="s" state="M"/>
    <connection from="eb_b.400" to="eb_c" fromLane="0" toLane="0" via=":eb_on_2_0" dir="s" state="M"/>
    <connection from="eb_b.400" to="eb_c" fromLane="1" toLane="1" via=":eb_on_2_1" dir="s" state="M"/>
    <connection from="eb_b.400" to="eb_c" fromLane="2" toLane="2" via=":eb_on_2_2" dir="s" state="M"/>
    <connection from="eb_b.400" to="eb_c" fromLane="3" toLane="3" via=":eb_on_2_3" dir="s" state="M"/>
    <connection from="eb_b.50" to="eb_b.100" fromLane="0" toLane="0" via=":eb_b.100_0_0" dir="s" state="M"/>
    <connection from="eb_b.50" to="eb_b.100" fromLane="1" toLane="1" via=":eb_b.100_0_1" dir="s" state="M"/>
    <connection from="eb_b.50" to="eb_b.100" fromLane="2" toLane="2" via=":eb_b.100_0_2" dir="s" state="M"/>
    <connection from="eb_b.50" to="eb_b.100" fromLane="3" toLane="3" via=":eb_b.100_0_3" dir="s" state="M"/>
    <connection from="eb_c" to="eb_c.49" fromLane="0" toLane="0" via=":eb_c.49_0_0" dir="s" state="M"/>
    <connection from="eb_c" to="eb_c.49" fromLane="1" toLane="1" via=":eb_c.49_0_1" dir="s" state="M"/>
    <connection from="eb_c" to="eb_c.49" fromLane="2" toLane="2" via=":eb_c.49_0_2" dir="s" state="M"/>
    <connection from="eb_c" to="eb_c.49" fromLane="3" toLane="3" via=":eb_c.49_0_3" dir="s" state="M"/>
    <connection from="eb_c.1037" to="eb_c.1086" fromLane="0" toLane="0" via=":eb_c.1086_0_0" dir="s" state="M"/>
    <connection from="eb_c.1037" to="eb_c.1086" fromLane="1" toLane="1" via=":eb_c.1086_0_1" dir="s" state="M"/>
    <connection from="eb_c.1037" to="eb_c.1086" fromLane="2" toLane="2" via=":eb_c.1086_0_2" dir="s" state="M"/>
    <connection from="eb_c.1037" to="eb_c.1086" fromLane="3" toLane="3" via=":eb_c.1086_0_3" dir="s" state="M"/>
    <connection from="eb_c.1086" to="eb_c.1136" fromLane="0" toLane="0" via=":eb_c.1136_0_0" dir="s" state="M"/>
    <connection from="eb_c.1086" to="eb_c.1136" fromLane="1" toLane="1" via=":eb_c.1136_0_1" dir="s" state="M"/>
    <connection from="eb_c.1086" to="eb_c.1136" fromLane="2" toLane="2" via=":eb_c.1136_0_2" dir="s" state="M"/>
    <connection from="eb_c.1086" to="eb_c.1136" fromLane="3" toLane="3" via=":eb_c.1136_0_3" dir="s" state="M"/>
    <connection from="eb_c.1136" to="eb_c.1185" fromLane="0" toLane="0" via=":eb_c.1185_0_0" dir="s" state="M"/>
    <connection from="eb_c.1136" to="eb_c.1185" fromLane="1" toLane="1" via=":eb_c.1185_0_1" dir="s" state="M"/>
    <connection from="eb_c.1136" to="eb_c.1185" fromLane="2" toLane="2" via=":eb_c.1185_0_2" dir="s" state="M"/>
    <connection from="eb_c.1136" to="eb_c.1185" fromLane="3" toLane="3" via=":eb_c.1185_0_3" dir="s" state="M"/>
    <connection from="eb_c.1185" to="eb_c.1235" fromLane="0" toLane="0" via=":eb_c.1235_0_0" dir="s" state="M"/>
    <connection from="eb_c.1185" to="eb_c.1235" fromLane="1" toLane="1" via=":eb_c.1235_0_1" dir="s" state="M"/>
    <connection from="eb_c.1185" to="eb_c.1235" fromLane="2" toLane="2" via=":eb_c.1235_0_2" dir="s" state="M"/>
    <connection from="eb_c.1185" to="eb_c.1235" fromLane="3" toLane="3" via=":eb_c.1235_0_3" dir="s" state="M"/>
    <connection from="eb_c.1235" to="eb_c.1284" fromLane="0" toLane="0" via=":eb_c.1284_0_0" dir="s" state="M"/>
    <connection from="eb_c.1235" to="eb_c.1284" fromLane="1" toLane="1" via=":eb_c.1284_0_1" dir="s" state="M"/>
    <connection from="eb_c.1235" to="eb_c.1284" fromLane="2" toLane="2" via=":eb_c.1284_0_2" dir="s" state="M"/>
    <connection from="eb_c.1235" to="eb_c.1284" fromLane="3" toLane="3" via=":eb_c.1284_0_3" dir="s" state="M"/>
    <connection from="eb_c.1284" to="eb_c.1333" fromLane="0" toLane="0" via=":eb_c.1333_0_0" dir="s" state="M"/>
    <connection from="eb_c.1284" to="eb_c.1333" fromLane="1" toLane="1" via=":eb_c.1333_0_1" dir="s" state="M"/>
    <connection from="eb_c.1284" to="eb_c.1333" fromLane="2" toLane="2" via=":eb_c.1333_0_2" dir="s" state="M"/>
    <connection from="eb_c.1284" to="eb_c.1333" fromLane="3" toLane="3" via=":eb_c.1333_0_3" dir="s" state="M"/>
    <connection from="eb_c.1333" to="eb_c.1383" fromLane="0" toLane="0" via=":eb_c.1383_0_0" dir="s" state="M"/>
    <connection from="eb_c.1333" to="eb_c.1383" fromLane="1" toLane="1" via=":eb_c.1383_0_1" dir="s" state="M"/>
    <connection from="eb_c.1333" to="eb_c.1383" fromLane="2" toLane="2" via=":eb_c.1383_0_2" dir="s" state="M"/>
    <connection from="eb_c.1333" to="eb_c.1383" fromLane="3" toLane="3" via=":eb_c.1383_0_3" dir="s" state="M"/>
    <connection from="eb_c.1383" to="eb_c.1432" fromLane="0" toLane="0" via=":eb_c.1432_0_0" dir="s" state="M"/>
    <connection from="eb_c.1383" to="eb_c.1432" fromLane="1" toLane="1" via=":eb_c.1432_0_1" dir="s" state="M"/>
    <connection from="eb_c.1383" to="eb_c.1432" fromLane="2" toLane="2" via=":eb_c.1432_0_2" dir="s" state="M"/>
    <connection from="eb_c.1383" to="eb_c.1432" fromLane="3" toLane="3" via=":eb_c.1432_0_3" dir="s" state="M"/>
    <connection from="eb_c.1432" to="eb_c.1482" fromLane="0" toLane="0" via=":eb_c.1482_0_0" dir="s" state="M"/>
    <connection from="eb_c.1432" to="eb_c.1482" fromLane="1" toLane="1" via=":eb_c.1482_0_1" dir="s" state="M"/>
    <connection from="eb_c.1432" to="eb_c.1482" fromLane="2" toLane="2" via=":eb_c.1482_0_2" dir="s" state="M"/>
    <connection from="eb_c.1432" to="eb_c.1482" fromLane="3" toLane="3" via=":eb_c.1482_0_3" dir="s" state="M"/>
    <connection from="eb_c.148" to="eb_c.198" fromLane="0" toLane="0" via=":eb_c.198_0_0" dir="s" state="M"/>
    <connection from="eb_c.148" to="eb_c.198" fromLane="1" toLane="1" via=":eb_c.198_0_1" dir="s" state="M"/>
    <connection from="eb_c.148" to="eb_c.198" fromLane="2" toLane="2" via=":eb_c.198_0_2" dir="s" state="M"/>
    <connection from="eb_c.148" to="eb_c.198" fromLane="3" toLane="3" via=":eb_c.198_0_3" dir="s" state="M"/>
    <connection from="eb_c.1482" to="eb_c.1531" fromLane="0" toLane="0" via=":eb_c.1531_0_0" dir="s" state="M"/>
    <connection from="eb_c.1482" to="eb_c.1531" fromLane="1" toLane="1" via=":eb_c.1531_0_1" dir="s" state="M"/>
    <connection from="eb_c.1482" to="eb_c.1531" fromLane="2" toLane="2" via=":eb_c.1531_0_2" dir="s" state="M"/>
    <connection from="eb_c.1482" to="eb_c.1531" fromLane="3" toLane="3" via=":eb_c.1531_0_3" dir="s" state="M"/>
    <connection from="eb_c.1531" to="eb_c.1580" fromLane="0" toLane="0" via=":eb_c.1580_0_0" dir="s" state="M"/>
    <connection from="eb_c.1531" to="eb_c.1580" fromLane="1" toLane="1" via=":eb_c.1580_0_1" dir="s" state="M"/>
    <connection from="eb_c.1531" to="eb_c.1580" fromLane="2" toLane="2" via=":eb_c.1580_0_2" dir="s" state="M"/>
    <connection from="eb_c.1531" to="eb_c.1580" fromLane="3" toLane="3" via=":eb_c.1580_0_3" dir="s" state="M"/>
    <connection from="eb_c.1580" to="eb_c.1630" fromLane="0" toLane="0" via=":eb_c.1630_0_0" dir="s" state="M"/>
    <connection from="eb_c.1580" to="eb_c.1630" fromLane="1" toLane="1" via=":eb_c.1630_0_1" dir="s" state="M"/>
    <connection from="eb_c.1580" to="eb_c.1630" fromLane="2" toLane="2" via=":eb_c.1630_0_2" dir="s" state="M"/>
    <connection from="eb_c.1580" to="eb_c.1630" fromLane="3" toLane="3" via=":eb_c.1630_0_3" dir="s" state="M"/>
    <connection from="eb_c.1630" to="eb_c.1679" fromLane="0" toLane="0" via=":eb_c.1679_0_0" dir="s" state="M"/>
    <connection from="eb_c.1630" to="eb_c.1679" fromLane="1" toLane="1" via=":eb_c.1679_0_1" dir="s" state="M"/>
    <connection from="eb_c.1630" to="eb_c.1679" fromLane="2" toLane="2" via=":eb_c.1679_0_2" dir="s" state="M"/>
    <connection from="eb_c.1630" to="eb_c.1679" fromLane="3" toLane="3" via=":eb_c.1679_0_3" dir="s" state="M"/>
    <connection from="eb_c.1679" to="eb_c.1728" fromLane="0" toLane="0" via=":eb_c.1728_0_0" dir="s" state="M"/>
    <connection from="eb_c.1679" to="eb_c.1728" fromLane="1" toLane="1" via=":eb_c.1728_0_1" dir="s" state="M"/>
    <connection from="eb_c.1679" to="eb_c.1728" fromLane="2" toLane="2" via=":eb_c.1728_0_2" dir="s" state="M"/>
    <connection from="eb_c.1679" to="eb_c.1728" fromLane="3" toLane="3" via=":eb_c.1728_0_3" dir="s" state="M"/>
    <connection from="eb_c.1728" to="eb_c.1778" fromLane="0" toLane="0" via=":eb_c.1778_0_0" dir="s" state="M"/>
    <connection from="eb_c.1728" to="eb_c.1778" fromLane="1" toLane="1" via=":eb_c.1778_0_1" dir="s" state="M"/>
    <connection from="eb_c.1728" to="eb_c.1778" fromLane="2" toLane="2" via=":eb_c.1778_0_2" dir="s" state="M"/>
    <connection from="eb_c.1728" to="eb_c.1778" fromLane="3" toLane="3" via=":eb_c.1778_0_3" dir="s" state="M"/>
    <connection from="eb_c.1778" to="eb_c.1827" fromLane="0" toLane="0" via=":eb_c.1827_0_0" dir="s" state="M"/>
    <connection from="eb_c.1778" to="eb_c.1827" fromLane="1" toLane="1" via=":eb_c.1827_0_1" dir="s" state="M"/>
    <connection from="eb_c.1778" to="eb_c.1827" fromLane="2" toLane="2" via=":eb_c.1827_0_2" dir="s" state="M"/>
    <connection from="eb_c.1778" to="eb_c.1827" fromLane="3" toLane="3" via=":eb_c.1827_0_3" dir="s" state="M"/>
    <connection from="eb_c.1827" to="eb_c.1877" fromLane="0" toLane="0" via=":eb_c.1877_0_0" dir="s" state="M"/>
    <connection from="eb_c.1827" to="eb_c.1877" fromLane="1" toLane="1" via=":eb_c.1877_0_1" dir="s" state="M"/>
    <connection from="eb_c.1827" to="eb_c.1877" fromLane="2" toLane="2" via=":eb_c.1877_0_2" dir="s" state="M"/>
    <connection from="eb_c.1827" to="eb_c.1877" fromLane="3" toLane="3" via=":eb_c.1877_0_3" dir="s" state="M"/>
    <connection from="eb_c.1877" to="eb_c.1926" fromLane="0" toLane="0" via=":eb_c.1926_0_0" dir="s" state="M"/>
    <connection from="eb_c.1877" to="eb_c.1926" fromLane="1" toLane="1" via=":eb_c.1926_0_1" dir="s" state="M"/>
    <connection from="eb_c.1877" to="eb_c.1926" fromLane="2" toLane="2" via=":eb_c.1926_0_2" dir="s" state="M"/>
    <connection from="eb_c.1877" to="eb_c.1926" fromLane="3" toLane="3" via=":eb_c.1926_0_3" dir="s" state="M"/>
    <connection from="eb_c.1926" to="eb_c.1975" fromLane="0" toLane="0" via=":eb_c.1975_0_0" dir="s" state="M"/>
    <connection from="eb_c.1926" to="eb_c.1975" fromLane="1" toLane="1" via=":eb_c.1975_0_1" dir="s" state="M"/>
    <connection from="eb_c.1926" to="eb_c.1975" fromLane="2" toLane="2" via=":eb_c.1975_0_2" dir="s" state="M"/>
    <connection from="eb_c.1926" to="eb_c.1975" fromLane="3" toLane="3" via=":eb_c.1975_0_3" dir="s" state="M"/>
    <connection from="eb_c.1975" to="eb_c.2025" fromLane="0" toLane="0" via=":eb_c.2025_0_0" dir="s" state="M"/>
    <connection from="eb_c.1975" to="eb_c.2025" fromLane="1" toLane="1" via=":eb_c.2025_0_1" dir="s" state="M"/>
    <connection from="eb_c.1975" to="eb_c.2025" fromLane="2" toLane="2" via=":eb_c.2025_0_2" dir="s" state="M"/>
    <connection from="eb_c.1975" to="eb_c.2025" fromLane="3" toLane="3" via=":eb_c.2025_0_3" dir="s" state="M"/>
    <connection from="eb_c.198" to="eb_c.247" fromLane="0" toLane="0" via=":eb_c.247_0_0" dir="s" state="M"/>
    <connection from="eb_c.198" to="eb_c.247" fromLane="1" toLane="1" via=":eb_c.247_0_1" dir="s" state="M"/>
    <connection from="eb_c.198" to="eb_c.247" fromLane="2" toLane="2" via=":eb_c.247_0_2" dir="s" state="M"/>
    <connection from="eb_c.198" to="eb_c.247" fromLane="3" toLane="3" via=":eb_c.247_0_3" dir="s" state="M"/>
    <connection from="eb_c.2025" to="eb_c.2074" fromLane="0" toLane="0" via=":eb_c.2074_0_0" dir="s" state="M"/>
    <connection from="eb_c.2025" to="eb_c.2074" fromLane="1" toLane="1" via=":eb_c.2074_0_1" dir="s" state="M"/>
    <connection from="eb_c.2025" to="eb_c.2074" fromLane="2" toLane="2" via=":eb_c.2074_0_2" dir="s" state="M"/>
    <connection from="eb_c.2025" to="eb_c.2074" fromLane="3" toLane="3" via=":eb_c.2074_0_3" dir="s" state="M"/>
    <connection from="eb_c.2074" to="eb_c.2124" fromLane="0" toLane="0" via=":eb_c.2124_0_0" dir="s" state="M"/>
    <connection from="eb_c.2074" to="eb_c.2124" fromLane="1" toLane="1" via=":eb_c.2124_0_1" dir="s" state="M"/>
    <connection from="eb_c.2074" to="eb_c.2124" fromLane="2" toLane="2" via=":eb_c.2124_0_2" dir="s" state="M"/>
    <connection from="eb_c.2074" to="eb_c.2124" fromLane="3" toLane="3" via=":eb_c.2124_0_3" dir="s" state="M"/>
    <connection from="eb_c.2124" to="eb_c.2173" fromLane="0" toLane="0" via=":eb_c.2173_0_0" dir="s" state="M"/>
    <connection from="eb_c.2124" to="eb_c.2173" fromLane="1" toLane="1" via=":eb_c.2173_0_1" dir="s" state="M"/>
    <connection from="eb_c.2124" to="eb_c.2173" fromLane="2" toLane="2" via=":eb_c.2173_0_2" dir="s" state="M"/>
    <connection from="eb_c.2124" to="eb_c.2173" fromLane="3" toLane="3" via=":eb_c.2173_0_3" dir="s" state="M"/>
    <connection from="eb_c.2173" to="eb_c.2222" fromLane="0" toLane="0" via=":eb_c.2222_0_0" dir="s" state="M"/>
    <connection from="eb_c.2173" to="eb_c.2222" fromLane="1" toLane="1" via=":eb_c.2222_0_1" dir="s" state="M"/>
    <connection from="eb_c.2173" to="eb_c.2222" fromLane="2" toLane="2" via=":eb_c.2222_0_2" dir="s" state="M"/>
    <connection from="eb_c.2173" to="eb_c.2222" fromLane="3" toLane="3" via=":eb_c.2222_0_3" dir="s" state="M"/>
    <connection from="eb_c.2222" to="eb_c.2272" fromLane="0" toLane="0" via=":eb_c.2272_0_0" dir="s" state="M"/>
    <connection from="eb_c.2222" to="eb_c.2272" fromLane="1" toLane="1" via=":eb_c.2272_0_1" dir="s" state="M"/>
    <connection from="eb_c.2222" to="eb_c.2272" fromLane="2" toLane="2" via=":eb_c.2272_0_2" dir="s" state="M"/>
    <connection from="eb_c.2222" to="eb_c.2272" fromLane="3" toLane="3" via=":eb_c.2272_0_3" dir="s" state="M"/>
    <connection from="eb_c.2272" to="eb_c.2321" fromLane="0" toLane="0" via=":eb_c.2321_0_0" dir="s" state="M"/>
    <connection from="eb_c.2272" to="eb_c.2321" fromLane="1" toLane="1" via=":eb_c.2321_0_1" dir="s" state="M"/>
    <connection from="eb_c.2272" to="eb_c.2321" fromLane="2" toLane="2" via=":eb_c.2321_0_2" dir="s" state="M"/>
    <connection from="eb_c.2272" to="eb_c.2321" fromLane="3" toLane="3" via=":eb_c.2321_0_3" dir="s" state="M"/>
    <connection from="eb_c.2321" to="eb_c.2370" fromLane="0" toLane="0" via=":eb_c.2370_0_0" dir="s" state="M"/>
    <connection from="eb_c.2321" to="eb_c.2370" fromLane="1" toLane="1" via=":eb_c.2370_0_1" dir="s" state="M"/>
    <connection from="eb_c.2321" to="eb_c.2370" fromLane="2" toLane="2" via=":eb_c.2370_0_2" dir="s" state="M"/>
    <connection from="eb_c.2321" to="eb_c.2370" fromLane="3" toLane="3" via=":eb_c.2370_0_3" dir="s" state="M"/>
    <connection from="eb_c.2370" to="eb_c.2420" fromLane="0" toLane="0" via=":eb_c.2420_0_0" dir="s" state="M"/>
    <connection from="eb_c.2370" to="eb_c.2420" fromLane="1" toLane="1" via=":eb_c.2420_0_1" dir="s" state="M"/>
    <connection from="eb_c.2370" to="eb_c.2420" fromLane="2" toLane="2" via=":eb_c.2420_0_2" dir="s" state="M"/>
    <connection from="eb_c.2370" to="eb_c.2420" fromLane="3" toLane="3" via=":eb_c.2420_0_3" dir="s" state="M"/>
    <connection from="eb_c.2420" to="eb_c.2469" fromLane="0" toLane="0" via=":eb_c.2469_0_0" dir="s" state="M"/>
    <connection from="eb_c.2420" to="eb_c.2469" fromLane="1" toLane="1" via=":eb_c.2469_0_1" dir="s" state="M"/>
    <connection from="eb_c.2420" to="eb_c.2469" fromLane="2" toLane="2" via=":eb_c.2469_0_2" dir="s" state="M"/>
    <connection from="eb_c.2420" to="eb_c.2469" fromLane="3" toLane="3" via=":eb_c.2469_0_3" dir="s" state="M"/>
    <connection from="eb_c.2469" to="eb_c.2519" fromLane="0" toLane="0" via=":eb_c.2519_0_0" dir="s" state="M"/>
    <connection from="eb_c.2469" to="eb_c.2519" fromLane="1" toLane="1" via=":eb_c.2519_0_1" dir="s" state="M"/>
    <connection from="eb_c.2469" to="eb_c.2519" fromLane="2" toLane="2" via=":eb_c.2519_0_2" dir="s" state="M"/>
    <connection from="eb_c.2469" to="eb_c.2519" fromLane="3" toLane="3" via=":eb_c.2519_0_3" dir="s" state="M"/>
    <connection from="eb_c.247" to="eb_c.296" fromLane="0" toLane="0" via=":eb_c.296_0_0" dir="s" state="M"/>
    <connection from="eb_c.247" to="eb_c.296" fromLane="1" toLane="1" via=":eb_c.296_0_1" dir="s" state="M"/>
    <connection from="eb_c.247" to="eb_c.296" fromLane="2" toLane="2" via=":eb_c.296_0_2" dir="s" state="M"/>
    <connection from="eb_c.247" to="eb_c.296" fromLane="3" toLane="3" via=":eb_c.296_0_3" dir="s" state="M"/>
    <connection from="eb_c.2519" to="eb_c.2568" fromLane="0" toLane="0" via=":eb_c.2568_0_0" dir="s" state="M"/>
    <connection from="eb_c.2519" to="eb_c.2568" fromLane="1" toLane="1" via=":eb_c.2568_0_1" dir="s" state="M"/>
    <connection from="eb_c.2519" to="eb_c.2568" fromLane="2" toLane="2" via=":eb_c.2568_0_2" dir="s" state="M"/>
    <connection from="eb_c.2519" to="eb_c.2568" fromLane="3" toLane="3" via=":eb_c.2568_0_3" dir="s" state="M"/>
    <connection from="eb_c.2568" to="eb_c.2617" fromLane="0" toLane="0" via=":eb_c.2617_0_0" dir="s" state="M"/>
    <connection from="eb_c.2568" to="eb_c.2617" fromLane="1" toLane="1" via=":eb_c.2617_0_1" dir="s" state="M"/>
    <connection from="eb_c.2568" to="eb_c.2617" fromLane="2" toLane="2" via=":eb_c.2617_0_2" dir="s" state="M"/>
    <connection from="eb_c.2568" to="eb_c.2617" fromLane="3" toLane="3" via=":eb_c.2617_0_3" dir="s" state="M"/>
    <connection from="eb_c.2617" to="eb_c.2667" fromLane="0" toLane="0" via=":eb_c.2667_0_0" dir="s" state="M"/>
    <connection from="eb_c.2617" to="eb_c.2667" fromLane="1" toLane="1" via=":eb_c.2667_0_1" dir="s" state="M"/>
    <connection from="eb_c.2617" to="eb_c.2667" fromLane="2" toLane="2" via=":eb_c.2667_0_2" dir="s" state="M"/>
    <connection from="eb_c.2617" to="eb_c.2667" fromLane="3" toLane="3" via=":eb_c.2667_0_3" dir="s" state="M"/>
    <connection from="eb_c.2667" to="eb_c.2716" fromLane="0" toLane="0" via=":eb_c.2716_0_0" dir="s" state="M"/>
    <connection from="eb_c.2667" to="eb_c.2716" fromLane="1" toLane="1" via=":eb_c.2716_0_1" dir="s" state="M"/>
    <connection from="eb_c.2667" to="eb_c.2716" fromLane="2" toLane="2" via=":eb_c.2716_0_2" dir="s" state="M"/>
    <connection from="eb_c.2667" to="eb_c.2716" fromLane="3" toLane="3" via=":eb_c.2716_0_3" dir="s" state="M"/>
    <connection from="eb_c.2716" to="eb_c.2766" fromLane="0" toLane="0" via=":eb_c.2766_0_0" dir="s" state="M"/>
    <connection from="eb_c.2716" to="eb_c.2766" fromLane="1" toLane="1" via=":eb_c.2766_0_1" dir="s" state="M"/>
    <connection from="eb_c.2716" to="eb_c.2766" fromLane="2" toLane="2" via=":eb_c.2766_0_2" dir="s" state="M"/>
    <connection from="eb_c.2716" to="eb_c.2766" fromLane="3" toLane="3" via=":eb_c.2766_0_3" dir="s" state="M"/>
    <connection from="eb_c.2766" to="eb_c.2815" fromLane="0" toLane="0" via=":eb_c.2815_0_0" dir="s" state="M"/>
    <connection from="eb_c.2766" to="eb_c.2815" fromLane="1" toLane="1" via=":eb_c.2815_0_1" dir="s" state="M"/>
    <connection from="eb_c.2766" to="eb_c.2815" fromLane="2" toLane="2" via=":eb_c.2815_0_2" dir="s" state="M"/>
    <connection from="eb_c.2766" to="eb_c.2815" fromLane="3" toLane="3" via=":eb_c.2815_0_3" dir="s" state="M"/>
    <connection from="eb_c.2815" to="eb_c.2864" fromLane="0" toLane="0" via=":eb_c.2864_0_0" dir="s" state="M"/>
    <connection from="eb_c.2815" to="eb_c.2864" fromLane="1" toLane="1" via=":eb_c.2864_0_1" dir="s" state="M"/>
    <connection from="eb_c.2815" to="eb_c.2864" fromLane="2" toLane="2" via=":eb_c.2864_0_2" dir="s" state="M"/>
    <connection from="eb_c.2815" to="eb_c.2864" fromLane="3" toLane="3" via=":eb_c.2864_0_3" dir="s" state="M"/>
    <connection from="eb_c.296" to="eb_c.346" fromLane="0" toLane="0" via=":eb_c.346_0_0" dir="s" state="M"/>
    <connection from="eb_c.296" to="eb_c.346" fromLane="1" toLane="1" via=":eb_c.346_0_1" dir="s" state="M"/>
    <connection from="eb_c.296" to="eb_c.346" fromLane="2" toLane="2" via=":eb_c.346_0_2" dir="s" state="M"/>
    <connection from="eb_c.296" to="eb_c.346" fromLane="3" toLane="3" via=":eb_c.346_0_3" dir="s" state="M"/>
    <connection from="eb_c.346" to="eb_c.395" fromLane="0" toLane="0" via=":eb_c.395_0_0" dir="s" state="M"/>
    <connection from="eb_c.346" to="eb_c.395" fromLane="1" toLane="1" via=":eb_c.395_0_1" dir="s" state="M"/>
    <connection from="eb_c.346" to="eb_c.395" fromLane="2" toLane="2" via=":eb_c.395_0_2" dir="s" state="M"/>
    <connection from="eb_c.346" to="eb_c.395" fromLane="3" toLane="3" via=":eb_c.395_0_3" dir="s" state="M"/>
    <connection from="eb_c.395" to="eb_c.444" fromLane="0" toLane="0" via=":eb_c.444_0_0" dir="s" state="M"/>
    <connection from="eb_c.395" to="eb_c.444" fromLane="1" toLane="1" via=":eb_c.444_0_1" dir="s" state="M"/>
    <connection from="eb_c.395" to="eb_c.444" fromLane="2" toLane="2" via=":eb_c.444_0_2" dir="s" state="M"/>
    <connection from="eb_c.395" to="eb_c.444" fromLane="3" toLane="3" via=":eb_c.444_0_3" dir="s" state="M"/>
    <connection from="eb_c.444" to="eb_c.494" fromLane="0" toLane="0" via=":eb_c.494_0_0" dir="s" state="M"/>
    <connection from="eb_c.444" to="eb_c.494" fromLane="1" toLane="1" via=":eb_c.494_0_1" dir="s" state="M"/>
    <connection from="eb_c.444" to="eb_c.494" fromLane="2" toLane="2" via=":eb_c.494_0_2" dir="s" state="M"/>
    <connection from="eb_c.444" to="eb_c.494" fromLane="3" toLane="3" via=":eb_c.494_0_3" dir="s" state="M"/>
    <connection from="eb_c.49" to="eb_c.99" fromLane="0" toLane="0" via=":eb_c.99_0_0" dir="s" state="M"/>
    <connection from="eb_c.49" to="eb_c.99" fromLane="1" toLane="1" via=":eb_c.99_0_1" dir="s" state="M"/>
    <connection from="eb_c.49" to="eb_c.99" fromLane="2" toLane="2" via=":eb_c.99_0_2" dir="s" state="M"/>
    <connection from="eb_c.49" to="eb_c.99" fromLane="3" toLane="3" via=":eb_c.99_0_3" dir="s" state="M"/>
    <connection from="eb_c.494" to="eb_c.543" fromLane="0" toLane="0" via=":eb_c.543_0_0" dir="s" state="M"/>
    <connection from="eb_c.494" to="eb_c.543" fromLane="1" toLane="1" via=":eb_c.543_0_1" dir="s" state="M"/>
    <connection from="eb_c.494" to="eb_c.543" fromLane="2" toLane="2" via=":eb_c.543_0_2" dir="s" state="M"/>
    <connection from="eb_c.494" to="eb_c.543" fromLane="3" toLane="3" via=":eb_c.543_0_3" dir="s" state="M"/>
    <connection from="eb_c.543" to="eb_c.593" fromLane="0" toLane="0" via=":eb_c.593_0_0" dir="s" state="M"/>
    <connection from="eb_c.543" to="eb_c.593" fromLane="1" toLane="1" via=":eb_c.593_0_1" dir="s" state="M"/>
    <connection from="eb_c.543" to="eb_c.593" fromLane="2" toLane="2" via=":eb_c.593_0_2" dir="s" state="M"/>
    <connection from="eb_c.543" to="eb_c.593" fromLane="3" toLane="3" via=":eb_c.593_0_3" dir="s" state="M"/>
    <connection from="eb_c.593" to="eb_c.642" fromLane="0" toLane="0" via=":eb_c.642_0_0" dir="s" state="M"/>
    <connection from="eb_c.593" to="eb_c.642" fromLane="1" toLane="1" via=":eb_c.642_0_1" dir="s" state="M"/>
    <connection from="eb_c.593" to="eb_c.642" fromLane="2" toLane="2" via=":eb_c.642_0_2" dir="s" state="M"/>
    <connection from="eb_c.593" to="eb_c.642" fromLane="3" toLane="3" via=":eb_c.642_0_3" dir="s" state="M"/>
    <connection from="eb_c.642" to="eb_c.691" fromLane="0" toLane="0" via=":eb_c.691_0_0" dir="s" state="M"/>
    <connection from="eb_c.642" to="eb_c.691" fromLane="1" toLane="1" via=":eb_c.691_0_1" dir="s" state="M"/>
    <connection from="eb_c.642" to="eb_c.691" fromLane="2" toLane="2" via=":eb_c.691_0_2" dir="s" state="M"/>
    <connection from="eb_c.642" to="eb_c.691" fromLane="3" toLane="3" via=":eb_c.691_0_3" dir="s" state="M"/>
    <connection from="eb_c.691" to="eb_c.741" fromLane="0" toLane="0" via=":eb_c.741_0_0" dir="s" state="M"/>
    <connection from="eb_c.691" to="eb_c.741" fromLane="1" toLane="1" via=":eb_c.741_0_1" dir="s" state="M"/>
    <connection from="eb_c.691" to="eb_c.741" fromLane="2" toLane="2" via=":eb_c.741_0_2" dir="s" state="M"/>
    <connection from="eb_c.691" to="eb_c.741" fromLane="3" toLane="3" via=":eb_c.741_0_3" dir="s" state="M"/>
    <connection from="eb_c.741" to="eb_c.790" fromLane="0" toLane="0" via=":eb_c.790_0_0" dir="s" state="M"/>
    <connection from="eb_c.741" to="eb_c.790" fromLane="1" toLane="1" via=":eb_c.790_0_1" dir="s" state="M"/>
    <connection from="eb_c.741" to="eb_c.790" fromLane="2" toLane="2" via=":eb_c.790_0_2" dir="s" state="M"/>
    <connection from="eb_c.741" to="eb_c.790" fromLane="3" toLane="3" via=":eb_c.790_0_3" dir="s" state="M"/>
    <connection from="eb_c.790" to="eb_c.840" fromLane="0" toLane="0" via=":eb_c.840_0_0" dir="s" state="M"/>
    <connection from="eb_c.790" to="eb_c.840" fromLane="1" toLane="1" via=":eb_c.840_0_1" dir="s" state="M"/>
    <connection from="eb_c.790" to="eb_c.840" fromLane="2" toLane="2" via=":eb_c.840_0_2" dir="s" state="M"/>
    <connection from="eb_c.790" to="eb_c.840" fromLane="3" toLane="3" via=":eb_c.840_0_3" dir="s" state="M"/>
    <connection from="eb_c.840" to="eb_c.889" fromLane="0" toLane="0" via=":eb_c.889_0_0" dir="s" state="M"/>
    <connection from="eb_c.840" to="eb_c.889" fromLane="1" toLane="1" via=":eb_c.889_0_1" dir="s" state="M"/>
    <connection from="eb_c.840" to="eb_c.889" fromLane="2" toLane="2" via=":eb_c.889_0_2" dir="s" state="M"/>
    <connection from="eb_c.840" to="eb_c.889" fromLane="3" toLane="3" via=":eb_c.889_0_3" dir="s" state="M"/>
    <connection from="eb_c.889" to="eb_c.938" fromLane="0" toLane="0" via=":eb_c.938_0_0" dir="s" state="M"/>
    <connection from="eb_c.889" to="eb_c.938" fromLane="1" toLane="1" via=":eb_c.938_0_1" dir="s" state="M"/>
    <connection from="eb_c.889" to="eb_c.938" fromLane="2" toLane="2" via=":eb_c.938_0_2" dir="s" state="M"/>
    <connection from="eb_c.889" to="eb_c.938" fromLane="3" toLane="3" via=":eb_c.938_0_3" dir="s" state="M"/>
    <connection from="eb_c.938" to="eb_c.988" fromLane="0" toLane="0" via=":eb_c.988_0_0" dir="s" state="M"/>
    <connection from="eb_c.938" to="eb_c.988" fromLane="1" toLane="1" via=":eb_c.988_0_1" dir="s" state="M"/>
    <connection from="eb_c.938" to="eb_c.988" fromLane="2" toLane="2" via=":eb_c.988_0_2" dir="s" state="M"/>
    <connection from="eb_c.938" to="eb_c.988" fromLane="3" toLane="3" via=":eb_c.988_0_3" dir="s" state="M"/>
    <connection from="eb_c.988" to="eb_c.1037" fromLane="0" toLane="0" via=":eb_c.1037_0_0" dir="s" state="M"/>
    <connection from="eb_c.988" to="eb_c.1037" fromLane="1" toLane="1" via=":eb_c.1037_0_1" dir="s" state="M"/>
    <connection from="eb_c.988" to="eb_c.1037" fromLane="2" toLane="2" via=":eb_c.1037_0_2" dir="s" state="M"/>
    <connection from="eb_c.988" to="eb_c.1037" fromLane="3" toLane="3" via=":eb_c.1037_0_3" dir="s" state="M"/>
    <connection from="eb_c.99" to="eb_c.148" fromLane="0" toLane="0" via=":eb_c.148_0_0" dir="s" state="M"/>
    <connection from="eb_c.99" to="eb_c.148" fromLane="1" toLane="1" via=":eb_c.148_0_1" dir="s" state="M"/>
    <connection from="eb_c.99" to="eb_c.148" fromLane="2" toLane="2" via=":eb_c.148_0_2" dir="s" state="M"/>
    <connection from="eb_c.99" to="eb_c.148" fromLane="3" toLane="3" via=":eb_c.148_0_3" dir="s" state="M"/>
    <connection from="eb_entry" to="eb_entry.43" fromLane="0" toLane="0" via=":eb_entry.43_0_0" dir="s" state="M"/>
    <connection from="eb_entry.130" to="eb_c" fromLane="0" toLane="0" via=":eb_on_0_0" dir="s" state="m"/>
    <connection from="eb_entry.130" to="eb_c" fromLane="0" toLane="1" via=":eb_on_0_1" dir="s" state="m"/>
    <connection from="eb_entry.43" to="eb_entry.87" fromLane="0" toLane="0" via=":eb_entry.87_0_0" dir="s" state="M"/>
    <connection from="eb_entry.87" to="eb_entry.130" fromLane="0" toLane="0" via=":eb_entry.130_0_0" dir="s" state="M"/>
    <connection from="eb_exit" to="eb_exit.46" fromLane="0" toLane="0" via=":eb_exit.46_0_0" dir="s" state="M"/>
    <connection from="eb_exit.137" to="s13" fromLane="0" toLane="0" via=":s1_2_0" dir="r" state="M"/>
    <connection from="eb_exit.137" to="s12" fromLane="0" toLane="0" via=":s1_3_0" dir="s" state="M"/>
    <connection from="eb_exit.46" to="eb_exit.91" fromLane="0" toLane="0" via=":eb_exit.91_0_0" dir="s" state="M"/>
    <connection from="eb_exit.91" to="eb_exit.137" fromLane="0" toLane="0" via=":eb_exit.137_0_0" dir="s" state="M"/>
    <connection from="n12" to="n12.40" fromLane="0" toLane="0" via=":n12.40_0_0" dir="s" state="M"/>
    <connection from="n12.40" to="n12.80" fromLane="0" toLane="0" via=":n12.80_0_0" dir="s" state="M"/>
    <connection from="n12.80" to="n24" fromLane="0" toLane="0" via=":n2_2_0" dir="r" state="M"/>
    <connection from="n12.80" to="wb_entry" fromLane="0" toLane="0" via=":n2_3_0" dir="s" state="m"/>
    <connection from="n13" to="n13.50" fromLane="0" toLane="0" via=":n13.50_1_0" dir="s" state="M"/>
    <connection from="n13.100" to="n34" fromLane="0" toLane="0" via=":n3_0_0" dir="l" state="M"/>
    <connection from="n13.50" to="n13.100" fromLane="0" toLane="0" via=":n13.100_1_0" dir="s" state="M"/>
    <connection from="n24" to="n24.50" fromLane="0" toLane="0" via=":n24.50_1_0" dir="s" state="M"/>
    <connection from="n24.100" to="-n34" fromLane="0" toLane="0" via=":n4_1_0" dir="r" state="M"/>
    <connection from="n24.50" to="n24.100" fromLane="0" toLane="0" via=":n24.100_1_0" dir="s" state="M"/>
    <connection from="n34" to="n34.40" fromLane="0" toLane="0" via=":n34.40_0_0" dir="s" state="M"/>
    <connection from="n34.40" to="n34.80" fromLane="0" toLane="0" via=":n34.80_0_0" dir="s" state="M"/>
    <connection from="n34.80" to="-n24" fromLane="0" toLane="0" via=":n4_0_0" dir="l" state="M"/>
    <connection from="s12" to="s12.40" fromLane="0" toLane="0" via=":s12.40_1_0" dir="s" state="M"/>
    <connection from="s12.40" to="s12.80" fromLane="0" toLane="0" via=":s12.80_1_0" dir="s" state="M"/>
    <connection from="s12.80" to="s24" fromLane="0" toLane="0" via=":s2_2_0" dir="r" state="M"/>
    <connection from="s12.80" to="eb_entry" fromLane="0" toLane="0" via=":s2_3_0" dir="s" state="m"/>
    <connection from="s13" to="s13.50" fromLane="0" toLane="0" via=":s13.50_0_0" dir="s" state="M"/>
    <connection from="s13.100" to="s34" fromLane="0" toLane="0" via=":s3_0_0" dir="l" state="M"/>
    <connection from="s13.50" to="s13.100" fromLane="0" toLane="0" via=":s13.100_0_0" dir="s" state="M"/>
    <connection from="s24" to="s24.50" fromLane="0" toLane="0" via=":s24.50_0_0" dir="s" state="M"/>
    <connection from="s24.100" to="-s34" fromLane="0" toLane="0" via=":s4_0_0" dir="r" state="M"/>
    <connection from="s24.50" to="s24.100" fromLane="0" toLane="0" via=":s24.100_0_0" dir="s" state="M"/>
    <connection from="s34" to="s34.40" fromLane="0" toLane="0" via=":s34.40_1_0" dir="s" state="M"/>
    <connection from="s34.40" to="s34.80" fromLane="0" toLane="0" via=":s34.80_1_0" dir="s" state="M"/>
    <connection from="s34.80" to="-s24" fromLane="0" toLane="0" via=":s4_1_0" dir="l" state="M"/>
    <connection from="wb_a" to="wb_a.50" fromLane="0" toLane="0" via=":wb_a.50_0_0" dir="s" state="M"/>
    <connection from="wb_a" to="wb_a.50" fromLane="1" toLane="1" via=":wb_a.50_0_1" dir="s" state="M"/>
    <connection from="wb_a" to="wb_a.50" fromLane="2" toLane="2" via=":wb_a.50_0_2" dir="s" state="M"/>
    <connection from="wb_a" to="wb_a.50" fromLane="3" toLane="3" via=":wb_a.50_0_3" dir="s" state="M"/>
    <connection from="wb_a.100" to="wb_a.150" fromLane="0" toLane="0" via=":wb_a.150_0_0" dir="s" state="M"/>
    <connection from="wb_a.100" to="wb_a.150" fromLane="1" toLane="1" via=":wb_a.150_0_1" dir="s" state="M"/>
    <connection from="wb_a.100" to="wb_a.150" fromLane="2" toLane="2" via=":wb_a.150_0_2" dir="s" state="M"/>
    <connection from="wb_a.100" to="wb_a.150" fromLane="3" toLane="3" via=":wb_a.150_0_3" dir="s" state="M"/>
    <connection from="wb_a.150" to="wb_exit" fromLane="0" toLane="0" via=":wb_off_0_0" dir="s" state="M"/>
    <connection from="wb_a.150" to="wb_b" fromLane="0" toLane="0" via=":wb_off_1_0" dir="s" state="M"/>
    <connection from="wb_a.150" to="wb_b" fromLane="1" toLane="1" via=":wb_off_1_1" dir="s" state="M"/>
    <connection from="wb_a.150" to="wb_b" fromLane="2" toLane="2" via=":wb_off_1_2" dir="s" state="M"/>
    <connection from="wb_a.150" to="wb_b" fromLane="3" toLane="3" via=":wb_off_1_3" dir="s" state="M"/>
    <connection from="wb_a.50" to="wb_a.100" fromLane="0" toLane="0" via=":wb_a.100_0_0" dir="s" state="M"/>
    <connection from="wb_a.50" to="wb_a.100" fromLane="1" toLane="1" via=":wb_a.100_0_1" dir="s" state="M"/>
    <connection from="wb_a.50" to="wb_a.100" fromLane="2" toLane="2" via=":wb_a.100_0_2" dir="s" state="M"/>
    <connection from="wb_a.50" to="wb_a.100" fromLane="3" toLane="3" via=":wb_a.100_0_3" dir="s" state="M"/>
    <connection from="wb_b" to="wb_b.50" fromLane="0" toLane="0" via=":wb_b.50_0_0" dir="s" state="M"/>
    <connection from="wb_b" to="wb_b.50" fromLane="1" toLane="1" via=":wb_b.50_0_1" dir="s" state="M"/>
    <connection from="wb_b" to="wb_b.50" fromLane="2" toLane="2" via=":wb_b.50_0_2" dir="s" state="M"/>
    <connection from="wb_b" to="wb_b.50" fromLane="3" toLane="3" via=":wb_b.50_0_3" dir="s" state="M"/>
    <connection from="wb_b.100" to="wb_b.150" fromLane="0" toLane="0" via=":wb_b.150_0_0" dir="s" state="M"/>
    <connection from="wb_b.100" to="wb_b.150" fromLane="1" toLane="1" via=":wb_b.150_0_1" dir="s" state="M"/>
    <connection from="wb_b.100" to="wb_b.150" fromLane="2" toLane="2" via=":wb_b.150_0_2" dir="s" state="M"/>
    <connection from="wb_b.100" to="wb_b.150" fromLane="3" toLane="3" via=":wb_b.150_0_3" dir="s" state="M"/>
    <connection from="wb_b.150" to="wb_b.200" fromLane="0" toLane="0" via=":wb_b.200_0_0" dir="s" state="M"/>
    <connection from="wb_b.150" to="wb_b.200" fromLane="1" toLane="1" via=":wb_b.200_0_1" dir="s" state="M"/>
    <connection from="wb_b.150" to="wb_b.200" fromLane="2" toLane="2" via=":wb_b.200_0_2" dir="s" state="M"/>
    <connection from="wb_b.150" to="wb_b.200" fromLane="3" toLane="3" via=":wb_b.200_0_3" dir="s" state="M"/>
    <connection from="wb_b.200" to="wb_b.250" fromLane="0" toLane="0" via=":wb_b.250_0_0" dir="s" state="M"/>
    <connection from="wb_b.200" to="wb_b.250" fromLane="1" toLane="1" via=":wb_b.250_0_1" dir="s" state="M"/>
    <connection from="wb_b.200" to="wb_b.250" fromLane="2" toLane="2" via=":wb_b.250_0_2" dir="s" state="M"/>
    <connection from="wb_b.200" to="wb_b.250" fromLane="3" toLane="3" via=":wb_b.250_0_3" dir="s" state="M"/>
    <connection from="wb_b.250" to="wb_b.300" fromLane="0" toLane="0" via=":wb_b.300_0_0" dir="s" state="M"/>
    <connection from="wb_b.250" to="wb_b.300" fromLane="1" toLane="1" via=":wb_b.300_0_1" dir="s" state="M"/>
    <connection from="wb_b.250" to="wb_b.300" fromLane="2" toLane="2" via=":wb_b.300_0_2" dir="s" state="M"/>
    <connection from="wb_b.250" to="wb_b.300" fromLane="3" toLane="3" via=":wb_b.300_0_3" dir="s" state="M"/>
    <connection from="wb_b.300" to="wb_b.350" fromLane="0" toLane="0" via=":wb_b.350_0_0" dir="s" state="M"/>
    <connection from="wb_b.300" to="wb_b.350" fromLane="1" toLane="1" via=":wb_b.350_0_1" dir="s" state="M"/>
    <connection from="wb_b.300" to="wb_b.350" fromLane="2" toLane="2" via=":wb_b.350_0_2" dir="s" state="M"/>
    <connection from="wb_b.300" to="wb_b.350" fromLane="3" toLane="3" via=":wb_b.350_0_3" dir="s" state="M"/>
    <connection from="wb_b.350" to="wb_b.400" fromLane="0" toLane="0" via=":wb_b.400_0_0" dir="s" state="M"/>
    <connection from="wb_b.350" to="wb_b.400" fromLane="1" toLane="1" via=":wb_b.400_0_1" dir="s" state="M"/>
    <connection from="wb_b.350" to="wb_b.400" fromLane="2" toLane="2" via=":wb_b.400_0_2" dir="s" state="M"/>
    <connection from="wb_b.350" to="wb_b.400" fromLane="3" toLane="3" via=":wb_b.400_0_3" dir="s" state="M"/>
    <connection from="wb_b.400" to="wb_c" fromLane="0" toLane="0" via=":wb_on_2_0" dir="s" state="M"/>
    <connection from="wb_b.400" to="wb_c" fromLane="1" toLane="1" via=":wb_on_2_1" dir="s" state="M"/>
    <connection from="wb_b.400" to="wb_c" fromLane="2" toLane="2" via=":wb_on_2_2" dir="s" state="M"/>
    <connection from="wb_b.400" to="wb_c" fromLane="3" toLane="3" via=":wb_on_2_3" dir="s" state="M"/>
    <connection from="wb_b.50" to="wb_b.100" fromLane="0" toLane="0" via=":wb_b.100_0_0" dir="s" state="M"/>
    <connection from="wb_b.50" to="wb_b.100" fromLane="1" toLane="1" via=":wb_b.100_0_1" dir="s" state="M"/>
    <connection from="wb_b.50" to="wb_b.100" fromLane="2" toLane="2" via=":wb_b.100_0_2" dir="s" state="M"/>
    <connection from="wb_b.50" to="wb_b.100" fromLane="3" toLane="3" via=":wb_b.100_0_3" dir="s" state="M"/>
    <connection from="wb_c" to="wb_c.49" fromLane="0" toLane="0" via=":wb_c.49_0_0" dir="s" state="M"/>
    <connection from="wb_c" to="wb_c.49" fromLane="1" toLane="1" via=":wb_c.49_0_1" dir="s" state="M"/>
    <connection from="wb_c" to="wb_c.49" fromLane="2" toLane="2" via=":wb_c.49_0_2" dir="s" state="M"/>
    <connection from="wb_c" to="wb_c.49" fromLane="3" toLane="3" via=":wb_c.49_0_3" dir="s" state="M"/>
    <connection from="wb_c.1037" to="wb_c.1087" fromLane="0" toLane="0" via=":wb_c.1087_0_0" dir="s" state="M"/>
    <connection from="wb_c.1037" to="wb_c.1087" fromLane="1" toLane="1" via=":wb_c.1087_0_1" dir="s" state="M"/>
    <connection from="wb_c.1037" to="wb_c.1087" fromLane="2" toLane="2" via=":wb_c.1087_0_2" dir="s" state="M"/>
    <connection from="wb_c.1037" to="wb_c.1087" fromLane="3" toLane="3" via=":wb_c.1087_0_3" dir="s" state="M"/>
    <connection from="wb_c.1087" to="wb_c.1136" fromLane="0" toLane="0" via=":wb_c.1136_0_0" dir="s" state="M"/>
    <connection from="wb_c.1087" to="wb_c.1136" fromLane="1" toLane="1" via=":wb_c.1136_0_1" dir="s" state="M"/>
    <connection from="wb_c.1087" to="wb_c.1136" fromLane="2" toLane="2" via=":wb_c.1136_0_2" dir="s" state="M"/>
    <connection from="wb_c.1087" to="wb_c.1136" fromLane="3" toLane="3" via=":wb_c.1136_0_3" dir="s" state="M"/>
    <connection from="wb_c.1136" to="wb_c.1185" fromLane="0" toLane="0" via=":wb_c.1185_0_0" dir="s" state="M"/>
    <connection from="wb_c.1136" to="wb_c.1185" fromLane="1" toLane="1" via=":wb_c.1185_0_1" dir="s" state="M"/>
    <connection from="wb_c.1136" to="wb_c.1185" fromLane="2" toLane="2" via=":wb_c.1185_0_2" dir="s" state="M"/>
    <connection from="wb_c.1136" to="wb_c.1185" fromLane="3" toLane="3" via=":wb_c.1185_0_3" dir="s" state="M"/>
    <connection from="wb_c.1185" to="wb_c.1235" fromLane="0" toLane="0" via=":wb_c.1235_0_0" dir="s" state="M"/>
    <connection from="wb_c.1185" to="wb_c.1235" fromLane="1" toLane="1" via=":wb_c.1235_0_1" dir="s" state="M"/>
    <connection from="wb_c.1185" to="wb_c.1235" fromLane="2" toLane="2" via=":wb_c.1235_0_2" dir="s" state="M"/>
    <connection from="wb_c.1185" to="wb_c.1235" fromLane="3" toLane="3" via=":wb_c.1235_0_3" dir="s" state="M"/>
    <connection from="wb_c.1235" to="wb_c.1284" fromLane="0" toLane="0" via=":wb_c.1284_0_0" dir="s" state="M"/>
    <connection from="wb_c.1235" to="wb_c.1284" fromLane="1" toLane="1" via=":wb_c.1284_0_1" dir="s" state="M"/>
    <connection from="wb_c.1235" to="wb_c.1284" fromLane="2" toLane="2" via=":wb_c.1284_0_2" dir="s" state="M"/>
    <connection from="wb_c.1235" to="wb_c.1284" fromLane="3" toLane="3" via=":wb_c.1284_0_3" dir="s" state="M"/>
    <connection from="wb_c.1284" to="wb_c.1334" fromLane="0" toLane="0" via=":wb_c.1334_0_0" dir="s" state="M"/>
    <connection from="wb_c.1284" to="wb_c.1334" fromLane="1" toLane="1" via=":wb_c.1334_0_1" dir="s" state="M"/>
    <connection from="wb_c.1284" to="wb_c.1334" fromLane="2" toLane="2" via=":wb_c.1334_0_2" dir="s" state="M"/>
    <connection from="wb_c.1284" to="wb_c.1334" fromLane="3" toLane="3" via=":wb_c.1334_0_3" dir="s" state="M"/>
    <connection from="wb_c.1334" to="wb_c.1383" fromLane="0" toLane="0" via=":wb_c.1383_0_0" dir="s" state="M"/>
    <connection from="wb_c.1334" to="wb_c.1383" fromLane="1" toLane="1" via=":wb_c.1383_0_1" dir="s" state="M"/>
    <connection from="wb_c.1334" to="wb_c.1383" fromLane="2" toLane="2" via=":wb_c.1383_0_2" dir="s" state="M"/>
    <connection from="wb_c.1334" to="wb_c.1383" fromLane="3" toLane="3" via=":wb_c.1383_0_3" dir="s" state="M"/>
    <connection from="wb_c.1383" to="wb_c.1432" fromLane="0" toLane="0" via=":wb_c.1432_0_0" dir="s" state="M"/>
    <connection from="wb_c.1383" to="wb_c.1432" fromLane="1" toLane="1" via=":wb_c.1432_0_1" dir="s" state="M"/>
    <connection from="wb_c.1383" to="wb_c.1432" fromLane="2" toLane="2" via=":wb_c.1432_0_2" dir="s" state="M"/>
    <connection from="wb_c.1383" to="wb_c.1432" fromLane="3" toLane="3" via=":wb_c.1432_0_3" dir="s" state="M"/>
    <connection from="wb_c.1432" to="wb_c.1482" fromLane="0" toLane="0" via=":wb_c.1482_0_0" dir="s" state="M"/>
    <connection from="wb_c.1432" to="wb_c.1482" fromLane="1" toLane="1" via=":wb_c.1482_0_1" dir="s" state="M"/>
    <connection from="wb_c.1432" to="wb_c.1482" fromLane="2" toLane="2" via=":wb_c.1482_0_2" dir="s" state="M"/>
    <connection from="wb_c.1432" to="wb_c.1482" fromLane="3" toLane="3" via=":wb_c.1482_0_3" dir="s" state="M"/>
    <connection from="wb_c.148" to="wb_c.198" fromLane="0" toLane="0" via=":wb_c.198_0_0" dir="s" state="M"/>
    <connection from="wb_c.148" to="wb_c.198" fromLane="1" toLane="1" via=":wb_c.198_0_1" dir="s" state="M"/>
    <connection from="wb_c.148" to="wb_c.198" fromLane="2" toLane="2" via=":wb_c.198_0_2" dir="s" state="M"/>
    <connection from="wb_c.148" to="wb_c.198" fromLane="3" toLane="3" via=":wb_c.198_0_3" dir="s" state="M"/>
    <connection from="wb_c.1482" to="wb_c.1531" fromLane="0" toLane="0" via=":wb_c.1531_0_0" dir="s" state="M"/>
    <connection from="wb_c.1482" to="wb_c.1531" fromLane="1" toLane="1" via=":wb_c.1531_0_1" dir="s" state="M"/>
    <connection from="wb_c.1482" to="wb_c.1531" fromLane="2" toLane="2" via=":wb_c.1531_0_2" dir="s" state="M"/>
    <connection from="wb_c.1482" to="wb_c.1531" fromLane="3" toLane="3" via=":wb_c.1531_0_3" dir="s" state="M"/>
    <connection from="wb_c.1531" to="wb_c.1581" fromLane="0" toLane="0" via=":wb_c.1581_0_0" dir="s" state="M"/>
    <connection from="wb_c.1531" to="wb_c.1581" fromLane="1" toLane="1" via=":wb_c.1581_0_1" dir="s" state="M"/>
    <connection from="wb_c.1531" to="wb_c.1581" fromLane="2" toLane="2" via=":wb_c.1581_0_2" dir="s" state="M"/>
    <connection from="wb_c.1531" to="wb_c.1581" fromLane="3" toLane="3" via=":wb_c.1581_0_3" dir="s" state="M"/>
    <connection from="wb_c.1581" to="wb_c.1630" fromLane="0" toLane="0" via=":wb_c.1630_0_0" dir="s" state="M"/>
    <connection from="wb_c.1581" to="wb_c.1630" fromLane="1" toLane="1" via=":wb_c.1630_0_1" dir="s" state="M"/>
    <connection from="wb_c.1581" to="wb_c.1630" fromLane="2" toLane="2" via=":wb_c.1630_0_2" dir="s" state="M"/>
    <connection from="wb_c.1581" to="wb_c.1630" fromLane="3" toLane="3" via=":wb_c.1630_0_3" dir="s" state="M"/>
    <connection from="wb_c.1630" to="wb_c.1679" fromLane="0" toLane="0" via=":wb_c.1679_0_0" dir="s" state="M"/>
    <connection from="wb_c.1630" to="wb_c.1679" fromLane="1" toLane="1" via=":wb_c.1679_0_1" dir="s" state="M"/>
    <connection from="wb_c.1630" to="wb_c.1679" fromLane="2" toLane="2" via=":wb_c.1679_0_2" dir="s" state="M"/>
    <connection from="wb_c.1630" to="wb_c.1679" fromLane="3" toLane="3" via=":wb_c.1679_0_3" dir="s" state="M"/>
    <connection from="wb_c.1679" to="wb_c.1729" fromLane="0" toLane="0" via=":wb_c.1729_0_0" dir="s" state="M"/>
    <connection from="wb_c.1679" to="wb_c.1729" fromLane="1" toLane="1" via=":wb_c.1729_0_1" dir="s" state="M"/>
    <connection from="wb_c.1679" to="wb_c.1729" fromLane="2" toLane="2" via=":wb_c.1729_0_2" dir="s" state="M"/>
    <connection from="wb_c.1679" to="wb_c.1729" fromLane="3" toLane="3" via=":wb_c.1729_0_3" dir="s" state="M"/>
    <connection from="wb_c.1729" to="wb_c.1778" fromLane="0" toLane="0" via=":wb_c.1778_0_0" dir="s" state="M"/>
    <connection from="wb_c.1729" to="wb_c.1778" fromLane="1" toLane="1" via=":wb_c.1778_0_1" dir="s" state="M"/>
    <connection from="wb_c.1729" to="wb_c.1778" fromLane="2" toLane="2" via=":wb_c.1778_0_2" dir="s" state="M"/>
    <connection from="wb_c.1729" to="wb_c.1778" fromLane="3" toLane="3" via=":wb_c.1778_0_3" dir="s" state="M"/>
    <connection from="wb_c.1778" to="wb_c.1828" fromLane="0" toLane="0" via=":wb_c.1828_0_0" dir="s" state="M"/>
    <connection from="wb_c.1778" to="wb_c.1828" fromLane="1" toLane="1" via=":wb_c.1828_0_1" dir="s" state="M"/>
    <connection from="wb_c.1778" to="wb_c.1828" fromLane="2" toLane="2" via=":wb_c.1828_0_2" dir="s" state="M"/>
    <connection from="wb_c.1778" to="wb_c.1828" fromLane="3" toLane="3" via=":wb_c.1828_0_3" dir="s" state="M"/>
    <connection from="wb_c.1828" to="wb_c.1877" fromLane="0" toLane="0" via=":wb_c.1877_0_0" dir="s" state="M"/>
    <connection from="wb_c.1828" to="wb_c.1877" fromLane="1" toLane="1" via=":wb_c.1877_0_1" dir="s" state="M"/>
    <connection from="wb_c.1828" to="wb_c.1877" fromLane="2" toLane="2" via=":wb_c.1877_0_2" dir="s" state="M"/>
    <connection from="wb_c.1828" to="wb_c.1877" fromLane="3" toLane="3" via=":wb_c.1877_0_3" dir="s" state="M"/>
    <connection from="wb_c.1877" to="wb_c.1926" fromLane="0" toLane="0" via=":wb_c.1926_0_0" dir="s" state="M"/>
    <connection from="wb_c.1877" to="wb_c.1926" fromLane="1" toLane="1" via=":wb_c.1926_0_1" dir="s" state="M"/>
    <connection from="wb_c.1877" to="wb_c.1926" fromLane="2" toLane="2" via=":wb_c.1926_0_2" dir="s" state="M"/>
    <connection from="wb_c.1877" to="wb_c.1926" fromLane="3" toLane="3" via=":wb_c.1926_0_3" dir="s" state="M"/>
    <connection from="wb_c.1926" to="wb_c.1976" fromLane="0" toLane="0" via=":wb_c.1976_0_0" dir="s" state="M"/>
    <connection from="wb_c.1926" to="wb_c.1976" fromLane="1" toLane="1" via=":wb_c.1976_0_1" dir="s" state="M"/>
    <connection from="wb_c.1926" to="wb_c.1976" fromLane="2" toLane="2" via=":wb_c.1976_0_2" dir="s" state="M"/>
    <connection from="wb_c.1926" to="wb_c.1976" fromLane="3" toLane="3" via=":wb_c.1976_0_3" dir="s" state="M"/>
    <connection from="wb_c.1976" to="wb_c.2025" fromLane="0" toLane="0" via=":wb_c.2025_0_0" dir="s" state="M"/>
    <connection from="wb_c.1976" to="wb_c.2025" fromLane="1" toLane="1" via=":wb_c.2025_0_1" dir="s" state="M"/>
    <connection from="wb_c.1976" to="wb_c.2025" fromLane="2" toLane="2" via=":wb_c.2025_0_2" dir="s" state="M"/>
    <connection from="wb_c.1976" to="wb_c.2025" fromLane="3" toLane="3" via=":wb_c.2025_0_3" dir="s" state="M"/>
    <connection from="wb_c.198" to="wb_c.247" fromLane="0" toLane="0" via=":wb_c.247_0_0" dir="s" state="M"/>
    <connection from="wb_c.198" to="wb_c.247" fromLane="1" toLane="1" via=":wb_c.247_0_1" dir="s" state="M"/>
    <connection from="wb_c.198" to="wb_c.247" fromLane="2" toLane="2" via=":wb_c.247_0_2" dir="s" state="M"/>
    <connection from="wb_c.198" to="wb_c.247" fromLane="3" toLane="3" via=":wb_c.247_0_3" dir="s" state="M"/>
    <connection from="wb_c.2025" to="wb_c.2075" fromLane="0" toLane="0" via=":wb_c.2075_0_0" dir="s" state="M"/>
    <connection from="wb_c.2025" to="wb_c.2075" fromLane="1" toLane="1" via=":wb_c.2075_0_1" dir="s" state="M"/>
    <connection from="wb_c.2025" to="wb_c.2075" fromLane="2" toLane="2" via=":wb_c.2075_0_2" dir="s" state="M"/>
    <connection from="wb_c.2025" to="wb_c.2075" fromLane="3" toLane="3" via=":wb_c.2075_0_3" dir="s" state="M"/>
    <connection from="wb_c.2075" to="wb_c.2124" fromLane="0" toLane="0" via=":wb_c.2124_0_0" dir="s" state="M"/>
    <connection from="wb_c.2075" to="wb_c.2124" fromLane="1" toLane="1" via=":wb_c.2124_0_1" dir="s" state="M"/>
    <connection from="wb_c.2075" to="wb_c.2124" fromLane="2" toLane="2" via=":wb_c.2124_0_2" dir="s" state="M"/>
    <connection from="wb_c.2075" to="wb_c.2124" fromLane="3" toLane="3" via=":wb_c.2124_0_3" dir="s" state="M"/>
    <connection from="wb_c.2124" to="wb_c.2173" fromLane="0" toLane="0" via=":wb_c.2173_0_0" dir="s" state="M"/>
    <connection from="wb_c.2124" to="wb_c.2173" fromLane="1" toLane="1" via=":wb_c.2173_0_1" dir="s" state="M"/>
    <connection from="wb_c.2124" to="wb_c.2173" fromLane="2" toLane="2" via=":wb_c.2173_0_2" dir="s" state="M"/>
    <connection from="wb_c.2124" to="wb_c.2173" fromLane="3" toLane="3" via=":wb_c.2173_0_3" dir="s" state="M"/>
    <connection from="wb_c.2173" to="wb_c.2223" fromLane="0" toLane="0" via=":wb_c.2223_0_0" dir="s" state="M"/>
    <connection from="wb_c.2173" to="wb_c.2223" fromLane="1" toLane="1" via=":wb_c.2223_0_1" dir="s" state="M"/>
    <connection from="wb_c.2173" to="wb_c.2223" fromLane="2" toLane="2" via=":wb_c.2223_0_2" dir="s" state="M"/>
    <connection from="wb_c.2173" to="wb_c.2223" fromLane="3" toLane="3" via=":wb_c.2223_0_3" dir="s" state="M"/>
    <connection from="wb_c.2223" to="wb_c.2272" fromLane="0" toLane="0" via=":wb_c.2272_0_0" dir="s" state="M"/>
    <connection from="wb_c.2223" to="wb_c.2272" fromLane="1" toLane="1" via=":wb_c.2272_0_1" dir="s" state="M"/>
    <connection from="wb_c.2223" to="wb_c.2272" fromLane="2" toLane="2" via=":wb_c.2272_0_2" dir="s" state="M"/>
    <connection from="wb_c.2223" to="wb_c.2272" fromLane="3" toLane="3" via=":wb_c.2272_0_3" dir="s" state="M"/>
    <connection from="wb_c.2272" to="wb_c.2322" fromLane="0" toLane="0" via=":wb_c.2322_0_0" dir="s" state="M"/>
    <connection from="wb_c.2272" to="wb_c.2322" fromLane="1" toLane="1" via=":wb_c.2322_0_1" dir="s" state="M"/>
    <connection from="wb_c.2272" to="wb_c.2322" fromLane="2" toLane="2" via=":wb_c.2322_0_2" dir="s" state="M"/>
    <connection from="wb_c.2272" to="wb_c.2322" fromLane="3" toLane="3" via=":wb_c.2322_0_3" dir="s" state="M"/>
    <connection from="wb_c.2322" to="wb_c.2371" fromLane="0" toLane="0" via=":wb_c.2371_0_0" dir="s" state="M"/>
    <connection from="wb_c.2322" to="wb_c.2371" fromLane="1" toLane="1" via=":wb_c.2371_0_1" dir="s" state="M"/>
    <connection from="wb_c.2322" to="wb_c.2371" fromLane="2" toLane="2" via=":wb_c.2371_0_2" dir="s" state="M"/>
    <connection from="wb_c.2322" to="wb_c.2371" fromLane="3" toLane="3" via=":wb_c.2371_0_3" dir="s" state="M"/>
    <connection from="wb_c.2371" to="wb_c.2420" fromLane="0" toLane="0" via=":wb_c.2420_0_0" dir="s" state="M"/>
    <connection from="wb_c.2371" to="wb_c.2420" fromLane="1" toLane="1" via=":wb_c.2420_0_1" dir="s" state="M"/>
    <connection from="wb_c.2371" to="wb_c.2420" fromLane="2" toLane="2" via=":wb_c.2420_0_2" dir="s" state="M"/>
    <connection from="wb_c.2371" to="wb_c.2420" fromLane="3" toLane="3" via=":wb_c.2420_0_3" dir="s" state="M"/>
    <connection from="wb_c.2420" to="wb_c.2470" fromLane="0" toLane="0" via=":wb_c.2470_0_0" dir="s" state="M"/>
    <connection from="wb_c.2420" to="wb_c.2470" fromLane="1" toLane="1" via=":wb_c.2470_0_1" dir="s" state="M"/>
    <connection from="wb_c.2420" to="wb_c.2470" fromLane="2" toLane="2" via=":wb_c.2470_0_2" dir="s" state="M"/>
    <connection from="wb_c.2420" to="wb_c.2470" fromLane="3" toLane="3" via=":wb_c.2470_0_3" dir="s" state="M"/>
    <connection from="wb_c.247" to="wb_c.296" fromLane="0" toLane="0" via=":wb_c.296_0_0" dir="s" state="M"/>
    <connection from="wb_c.247" to="wb_c.296" fromLane="1" toLane="1" via=":wb_c.296_0_1" dir="s" state="M"/>
    <connection from="wb_c.247" to="wb_c.296" fromLane="2" toLane="2" via=":wb_c.296_0_2" dir="s" state="M"/>
    <connection from="wb_c.247" to="wb_c.296" fromLane="3" toLane="3" via=":wb_c.296_0_3" dir="s" state="M"/>
    <connection from="wb_c.2470" to="wb_c.2519" fromLane="0" toLane="0" via=":wb_c.2519_0_0" dir="s" state="M"/>
    <connection from="wb_c.2470" to="wb_c.2519" fromLane="1" toLane="1" via=":wb_c.2519_0_1" dir="s" state="M"/>
    <connection from="wb_c.2470" to="wb_c.2519" fromLane="2" toLane="2" via=":wb_c.2519_0_2" dir="s" state="M"/>
    <connection from="wb_c.2470" to="wb_c.2519" fromLane="3" toLane="3" via=":wb_c.2519_0_3" dir="s" state="M"/>
    <connection from="wb_c.2519" to="wb_c.2569" fromLane="0" toLane="0" via=":wb_c.2569_0_0" dir="s" state="M"/>
    <connection from="wb_c.2519" to="wb_c.2569" fromLane="1" toLane="1" via=":wb_c.2569_0_1" dir="s" state="M"/>
    <connection from="wb_c.2519" to="wb_c.2569" fromLane="2" toLane="2" via=":wb_c.2569_0_2" dir="s" state="M"/>
    <connection from="wb_c.2519" to="wb_c.2569" fromLane="3" toLane="3" via=":wb_c.2569_0_3" dir="s" state="M"/>
    <connection from="wb_c.2569" to="wb_c.2618" fromLane="0" toLane="0" via=":wb_c.2618_0_0" dir="s" state="M"/>
    <connection from="wb_c.2569" to="wb_c.2618" fromLane="1" toLane="1" via=":wb_c.2618_0_1" dir="s" state="M"/>
    <connection from="wb_c.2569" to="wb_c.2618" fromLane="2" toLane="2" via=":wb_c.2618_0_2" dir="s" state="M"/>
    <connection from="wb_c.2569" to="wb_c.2618" fromLane="3" toLane="3" via=":wb_c.2618_0_3" dir="s" state="M"/>
    <connection from="wb_c.2618" to="wb_c.2667" fromLane="0" toLane="0" via=":wb_c.2667_0_0" dir="s" state="M"/>
    <connection from="wb_c.2618" to="wb_c.2667" fromLane="1" toLane="1" via=":wb_c.2667_0_1" dir="s" state="M"/>
    <connection from="wb_c.2618" to="wb_c.2667" fromLane="2" toLane="2" via=":wb_c.2667_0_2" dir="s" state="M"/>
    <connection from="wb_c.2618" to="wb_c.2667" fromLane="3" toLane="3" via=":wb_c.2667_0_3" dir="s" state="M"/>
    <connection from="wb_c.2667" to="wb_c.2717" fromLane="0" toLane="0" via=":wb_c.2717_0_0" dir="s" state="M"/>
    <connection from="wb_c.2667" to="wb_c.2717" fromLane="1" toLane="1" via=":wb_c.2717_0_1" dir="s" state="M"/>
    <connection from="wb_c.2667" to="wb_c.2717" fromLane="2" toLane="2" via=":wb_c.2717_0_2" dir="s" state="M"/>
    <connection from="wb_c.2667" to="wb_c.2717" fromLane="3" toLane="3" via=":wb_c.2717_0_3" dir="s" state="M"/>
    <connection from="wb_c.2717" to="wb_c.2766" fromLane="0" toLane="0" via=":wb_c.2766_0_0" dir="s" state="M"/>
    <connection from="wb_c.2717" to="wb_c.2766" fromLane="1" toLane="1" via=":wb_c.2766_0_1" dir="s" state="M"/>
    <connection from="wb_c.2717" to="wb_c.2766" fromLane="2" toLane="2" via=":wb_c.2766_0_2" dir="s" state="M"/>
    <connection from="wb_c.2717" to="wb_c.2766" fromLane="3" toLane="3" via=":wb_c.2766_0_3" dir="s" state="M"/>
    <connection from="wb_c.2766" to="wb_c.2816" fromLane="0" toLane="0" via=":wb_c.2816_0_0" dir="s" state="M"/>
    <connection from="wb_c.2766" to="wb_c.2816" fromLane="1" toLane="1" via=":wb_c.2816_0_1" dir="s" state="M"/>
    <connection from="wb_c.2766" to="wb_c.2816" fromLane="2" toLane="2" via=":wb_c.2816_0_2" dir="s" state="M"/>
    <connection from="wb_c.2766" to="wb_c.2816" fromLane="3" toLane="3" via=":wb_c.2816_0_3" dir="s" state="M"/>
    <connection from="wb_c.2816" to="wb_c.2865" fromLane="0" toLane="0" via=":wb_c.2865_0_0" dir="s" state="M"/>
    <connection from="wb_c.2816" to="wb_c.2865" fromLane="1" toLane="1" via=":wb_c.2865_0_1" dir="s" state="M"/>
    <connection from="wb_c.2816" to="wb_c.2865" fromLane="2" toLane="2" via=":wb_c.2865_0_2" dir="s" state="M"/>
    <connection from="wb_c.2816" to="wb_c.2865" fromLane="3" toLane="3" via=":wb_c.2865_0_3" dir="s" state="M"/>
    <connection from="wb_c.2865" to="wb_c.2914" fromLane="0" toLane="0" via=":wb_c.2914_0_0" dir="s" state="M"/>
    <connection from="wb_c.2865" to="wb_c.2914" fromLane="1" toLane="1" via=":wb_c.2914_0_1" dir="s" state="M"/>
    <connection from="wb_c.2865" to="wb_c.2914" fromLane="2" toLane="2" via=":wb_c.2914_0_2" dir="s" state="M"/>
    <connection from="wb_c.2865" to="wb_c.2914" fromLane="3" toLane="3" via=":wb_c.2914_0_3" dir="s" state="M"/>
    <connection from="wb_c.296" to="wb_c.346" fromLane="0" toLane="0" via=":wb_c.346_0_0" dir="s" state="M"/>
    <connection from="wb_c.296" to="wb_c.346" fromLane="1" toLane="1" via=":wb_c.346_0_1" dir="s" state="M"/>
    <connection from="wb_c.296" to="wb_c.346" fromLane="2" toLane="2" via=":wb_c.346_0_2" dir="s" state="M"/>
    <connection from="wb_c.296" to="wb_c.346" fromLane="3" toLane="3" via=":wb_c.346_0_3" dir="s" state="M"/>
    <connection from="wb_c.346" to="wb_c.395" fromLane="0" toLane="0" via=":wb_c.395_0_0" dir="s" state="M"/>
    <connection from="wb_c.346" to="wb_c.395" fromLane="1" toLane="1" via=":wb_c.395_0_1" dir="s" state="M"/>
    <connection from="wb_c.346" to="wb_c.395" fromLane="2" toLane="2" via=":wb_c.395_0_2" dir="s" state="M"/>
    <connection from="wb_c.346" to="wb_c.395" fromLane="3" toLane="3" via=":wb_c.395_0_3" dir="s" state="M"/>
    <connection from="wb_c.395" to="wb_c.445" fromLane="0" toLane="0" via=":wb_c.445_0_0" dir="s" state="M"/>
    <connection from="wb_c.395" to="wb_c.445" fromLane="1" toLane="1" via=":wb_c.445_0_1" dir="s" state="M"/>
    <connection from="wb_c.395" to="wb_c.445" fromLane="2" toLane="2" via=":wb_c.445_0_2" dir="s" state="M"/>
    <connection from="wb_c.395" to="wb_c.445" fromLane="3" toLane="3" via=":wb_c.445_0_3" dir="s" state="M"/>
    <connection from="wb_c.445" to="wb_c.494" fromLane="0" toLane="0" via=":wb_c.494_0_0" dir="s" state="M"/>
    <connection from="wb_c.445" to="wb_c.494" fromLane="1" toLane="1" via=":wb_c.494_0_1" dir="s" state="M"/>
    <connection from="wb_c.445" to="wb_c.494" fromLane="2" toLane="2" via=":wb_c.494_0_2" dir="s" state="M"/>
    <connection from="wb_c.445" to="wb_c.494" fromLane="3" toLane="3" via=":wb_c.494_0_3" dir="s" state="M"/>
    <connection from="wb_c.49" to="wb_c.99" fromLane="0" toLane="0" via=":wb_c.99_0_0" dir="s" state="M"/>
    <connection from="wb_c.49" to="wb_c.99" fromLane="1" toLane="1" via=":wb_c.99_0_1" dir="s" state="M"/>
    <connection from="wb_c.49" to="wb_c.99" fromLane="2" toLane="2" via=":wb_c.99_0_2" dir="s" state="M"/>
    <connection from="wb_c.49" to="wb_c.99" fromLane="3" toLane="3" via=":wb_c.99_0_3" dir="s" state="M"/>
    <connection from="wb_c.494" to="wb_c.543" fromLane="0" toLane="0" via=":wb_c.543_0_0" dir="s" state="M"/>
    <connection from="wb_c.494" to="wb_c.543" fromLane="1" toLane="1" via=":wb_c.543_0_1" dir="s" state="M"/>
    <connection from="wb_c.494" to="wb_c.543" fromLane="2" toLane="2" via=":wb_c.543_0_2" dir="s" state="M"/>
    <connection from="wb_c.494" to="wb_c.543" fromLane="3" toLane="3" via=":wb_c.543_0_3" dir="s" state="M"/>
    <connection from="wb_c.543" to="wb_c.593" fromLane="0" toLane="0" via=":wb_c.593_0_0" dir="s" state="M"/>
    <connection from="wb_c.543" to="wb_c.593" fromLane="1" toLane="1" via=":wb_c.593_0_1" dir="s" state="M"/>
    <connection from="wb_c.543" to="wb_c.593" fromLane="2" toLane="2" via=":wb_c.593_0_2" dir="s" state="M"/>
    <connection from="wb_c.543" to="wb_c.593" fromLane="3" toLane="3" via=":wb_c.593_0_3" dir="s" state="M"/>
    <connection from="wb_c.593" to="wb_c.642" fromLane="0" toLane="0" via=":wb_c.642_0_0" dir="s" state="M"/>
    <connection from="wb_c.593" to="wb_c.642" fromLane="1" toLane="1" via=":wb_c.642_0_1" dir="s" state="M"/>
    <connection from="wb_c.593" to="wb_c.642" fromLane="2" toLane="2" via=":wb_c.642_0_2" dir="s" state="M"/>
    <connection from="wb_c.593" to="wb_c.642" fromLane="3" toLane="3" via=":wb_c.642_0_3" dir="s" state="M"/>
    <connection from="wb_c.642" to="wb_c.692" fromLane="0" toLane="0" via=":wb_c.692_0_0" dir="s" state="M"/>
    <connection from="wb_c.642" to="wb_c.692" fromLane="1" toLane="1" via=":wb_c.692_0_1" dir="s" state="M"/>
    <connection from="wb_c.642" to="wb_c.692" fromLane="2" toLane="2" via=":wb_c.692_0_2" dir="s" state="M"/>
    <connection from="wb_c.642" to="wb_c.692" fromLane="3" toLane="3" via=":wb_c.692_0_3" dir="s" state="M"/>
    <connection from="wb_c.692" to="wb_c.741" fromLane="0" toLane="0" via=":wb_c.741_0_0" dir="s" state="M"/>
    <connection from="wb_c.692" to="wb_c.741" fromLane="1" toLane="1" via=":wb_c.741_0_1" dir="s" state="M"/>
    <connection from="wb_c.692" to="wb_c.741" fromLane="2" toLane="2" via=":wb_c.741_0_2" dir="s" state="M"/>
    <connection from="wb_c.692" to="wb_c.741" fromLane="3" toLane="3" via=":wb_c.741_0_3" dir="s" state="M"/>
    <connection from="wb_c.741" to="wb_c.790" fromLane="0" toLane="0" via=":wb_c.790_0_0" dir="s" state="M"/>
    <connection from="wb_c.741" to="wb_c.790" fromLane="1" toLane="1" via=":wb_c.790_0_1" dir="s" state="M"/>
    <connection from="wb_c.741" to="wb_c.790" fromLane="2" toLane="2" via=":wb_c.790_0_2" dir="s" state="M"/>
    <connection from="wb_c.741" to="wb_c.790" fromLane="3" toLane="3" via=":wb_c.790_0_3" dir="s" state="M"/>
    <connection from="wb_c.790" to="wb_c.840" fromLane="0" toLane="0" via=":wb_c.840_0_0" dir="s" state="M"/>
    <connection from="wb_c.790" to="wb_c.840" fromLane="1" toLane="1" via=":wb_c.840_0_1" dir="s" state="M"/>
    <connection from="wb_c.790" to="wb_c.840" fromLane="2" toLane="2" via=":wb_c.840_0_2" dir="s" state="M"/>
    <connection from="wb_c.790" to="wb_c.840" fromLane="3" toLane="3" via=":wb_c.840_0_3" dir="s" state="M"/>
    <connection from="wb_c.840" to="wb_c.889" fromLane="0" toLane="0" via=":wb_c.889_0_0" dir="s" state="M"/>
    <connection from="wb_c.840" to="wb_c.889" fromLane="1" toLane="1" via=":wb_c.889_0_1" dir="s" state="M"/>
    <connection from="wb_c.840" to="wb_c.889" fromLane="2" toLane="2" via=":wb_c.889_0_2" dir="s" state="M"/>
    <connection from="wb_c.840" to="wb_c.889" fromLane="3" toLane="3" via=":wb_c.889_0_3" dir="s" state="M"/>
    <connection from="wb_c.889" to="wb_c.939" fromLane="0" toLane="0" via=":wb_c.939_0_0" dir="s" state="M"/>
    <connection from="wb_c.889" to="wb_c.939" fromLane="1" toLane="1" via=":wb_c.939_0_1" dir="s" state="M"/>
    <connection from="wb_c.889" to="wb_c.939" fromLane="2" toLane="2" via=":wb_c.939_0_2" dir="s" state="M"/>
    <connection from="wb_c.889" to="wb_c.939" fromLane="3" toLane="3" via=":wb_c.939_0_3" dir="s" state="M"/>
    <connection from="wb_c.939" to="wb_c.988" fromLane="0" toLane="0" via=":wb_c.988_0_0" dir="s" state="M"/>
    <connection from="wb_c.939" to="wb_c.988" fromLane="1" toLane="1" via=":wb_c.988_0_1" dir="s" state="M"/>
    <connection from="wb_c.939" to="wb_c.988" fromLane="2" toLane="2" via=":wb_c.988_0_2" dir="s" state="M"/>
    <connection from="wb_c.939" to="wb_c.988" fromLane="3" toLane="3" via=":wb_c.988_0_3" dir="s" state="M"/>
    <connection from="wb_c.988" to="wb_c.1037" fromLane="0" toLane="0" via=":wb_c.1037_0_0" dir="s" state="M"/>
    <connection from="wb_c.988" to="wb_c.1037" fromLane="1" toLane="1" via=":wb_c.1037_0_1" dir="s" state="M"/>
    <connection from="wb_c.988" to="wb_c.1037" fromLane="2" toLane="2" via=":wb_c.1037_0_2" dir="s" state="M"/>
    <connection from="wb_c.988" to="wb_c.1037" fromLane="3" toLane="3" via=":wb_c.1037_0_3" dir="s" state="M"/>
    <connection from="wb_c.99" to="wb_c.148" fromLane="0" toLane="0" via=":wb_c.148_0_0" dir="s" state="M"/>
    <connection from="wb_c.99" to="wb_c.148" fromLane="1" toLane="1" via=":wb_c.148_0_1" dir="s" state="M"/>
    <connection from="wb_c.99" to="wb_c.148" fromLane="2" toLane="2" via=":wb_c.148_0_2" dir="s" state="M"/>
    <connection from="wb_c.99" to="wb_c.148" fromLane="3" toLane="3" via=":wb_c.148_0_3" dir="s" state="M"/>
    <connection from="wb_entry" to="wb_entry.43" fromLane="0" toLane="0" via=":wb_entry.43_0_0" dir="s" state="M"/>
    <connection from="wb_entry.130" to="wb_c" fromLane="0" toLane="0" via=":wb_on_0_0" dir="s" state="m"/>
    <connection from="wb_entry.130" to="wb_c" fromLane="0" toLane="1" via=":wb_on_0_1" dir="s" state="m"/>
    <connection from="wb_entry.43" to="wb_entry.87" fromLane="0" toLane="0" via=":wb_entry.87_0_0" dir="s" state="M"/>
    <connection from="wb_entry.87" to="wb_entry.130" fromLane="0" toLane="0" via=":wb_entry.130_0_0" dir="s" state="M"/>
    <connection from="wb_exit" to="wb_exit.46" fromLane="0" toLane="0" via=":wb_exit.46_0_0" dir="s" state="M"/>
    <connection from="wb_exit.137" to="n13" fromLane="0" toLane="0" via=":n1_1_0" dir="r" state="M"/>
    <connection from="wb_exit.137" to="n12" fromLane="0" toLane="0" via=":n1_2_0" dir="s" state="M"/>
    <connection from="wb_exit.46" to="wb_exit.91" fromLane="0" toLane="0" via=":wb_exit.91_0_0" dir="s" state="M"/>
    <connection from="wb_exit.91" to="wb_exit.137" fromLane="0" toLane="0" via=":wb_exit.137_0_0" dir="s" state="M"/>

    <connection from=":eb_a.100_0" to="eb_a.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_a.100_0" to="eb_a.100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_a.100_0" to="eb_a.100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_a.100_0" to="eb_a.100" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_a.150_0" to="eb_a.150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_a.150_0" to="eb_a.150" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_a.150_0" to="eb_a.150" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_a.150_0" to="eb_a.150" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_a.200_0" to="eb_a.200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_a.200_0" to="eb_a.200" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_a.200_0" to="eb_a.200" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_a.200_0" to="eb_a.200" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_a.50_0" to="eb_a.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_a.50_0" to="eb_a.50" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_a.50_0" to="eb_a.50" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_a.50_0" to="eb_a.50" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.100_0" to="eb_b.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.100_0" to="eb_b.100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.100_0" to="eb_b.100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.100_0" to="eb_b.100" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.150_0" to="eb_b.150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.150_0" to="eb_b.150" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.150_0" to="eb_b.150" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.150_0" to="eb_b.150" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.200_0" to="eb_b.200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.200_0" to="eb_b.200" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.200_0" to="eb_b.200" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.200_0" to="eb_b.200" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.250_0" to="eb_b.250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.250_0" to="eb_b.250" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.250_0" to="eb_b.250" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.250_0" to="eb_b.250" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.300_0" to="eb_b.300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.300_0" to="eb_b.300" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.300_0" to="eb_b.300" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.300_0" to="eb_b.300" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.350_0" to="eb_b.350" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.350_0" to="eb_b.350" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.350_0" to="eb_b.350" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.350_0" to="eb_b.350" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.400_0" to="eb_b.400" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.400_0" to="eb_b.400" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.400_0" to="eb_b.400" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.400_0" to="eb_b.400" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_b.50_0" to="eb_b.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_b.50_0" to="eb_b.50" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_b.50_0" to="eb_b.50" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_b.50_0" to="eb_b.50" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1037_0" to="eb_c.1037" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1037_0" to="eb_c.1037" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1037_0" to="eb_c.1037" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1037_0" to="eb_c.1037" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1086_0" to="eb_c.1086" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1086_0" to="eb_c.1086" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1086_0" to="eb_c.1086" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1086_0" to="eb_c.1086" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1136_0" to="eb_c.1136" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1136_0" to="eb_c.1136" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1136_0" to="eb_c.1136" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1136_0" to="eb_c.1136" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1185_0" to="eb_c.1185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1185_0" to="eb_c.1185" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1185_0" to="eb_c.1185" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1185_0" to="eb_c.1185" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1235_0" to="eb_c.1235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1235_0" to="eb_c.1235" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1235_0" to="eb_c.1235" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1235_0" to="eb_c.1235" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1284_0" to="eb_c.1284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1284_0" to="eb_c.1284" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1284_0" to="eb_c.1284" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1284_0" to="eb_c.1284" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1333_0" to="eb_c.1333" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1333_0" to="eb_c.1333" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1333_0" to="eb_c.1333" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1333_0" to="eb_c.1333" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1383_0" to="eb_c.1383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1383_0" to="eb_c.1383" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1383_0" to="eb_c.1383" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1383_0" to="eb_c.1383" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1432_0" to="eb_c.1432" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1432_0" to="eb_c.1432" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1432_0" to="eb_c.1432" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1432_0" to="eb_c.1432" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.148_0" to="eb_c.148" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.148_0" to="eb_c.148" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.148_0" to="eb_c.148" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.148_0" to="eb_c.148" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1482_0" to="eb_c.1482" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1482_0" to="eb_c.1482" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1482_0" to="eb_c.1482" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1482_0" to="eb_c.1482" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1531_0" to="eb_c.1531" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1531_0" to="eb_c.1531" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1531_0" to="eb_c.1531" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1531_0" to="eb_c.1531" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1580_0" to="eb_c.1580" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1580_0" to="eb_c.1580" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1580_0" to="eb_c.1580" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1580_0" to="eb_c.1580" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1630_0" to="eb_c.1630" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1630_0" to="eb_c.1630" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1630_0" to="eb_c.1630" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1630_0" to="eb_c.1630" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1679_0" to="eb_c.1679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1679_0" to="eb_c.1679" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1679_0" to="eb_c.1679" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1679_0" to="eb_c.1679" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1728_0" to="eb_c.1728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1728_0" to="eb_c.1728" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1728_0" to="eb_c.1728" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1728_0" to="eb_c.1728" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1778_0" to="eb_c.1778" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1778_0" to="eb_c.1778" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1778_0" to="eb_c.1778" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1778_0" to="eb_c.1778" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1827_0" to="eb_c.1827" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1827_0" to="eb_c.1827" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1827_0" to="eb_c.1827" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1827_0" to="eb_c.1827" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1877_0" to="eb_c.1877" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1877_0" to="eb_c.1877" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1877_0" to="eb_c.1877" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1877_0" to="eb_c.1877" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1926_0" to="eb_c.1926" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1926_0" to="eb_c.1926" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1926_0" to="eb_c.1926" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1926_0" to="eb_c.1926" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.1975_0" to="eb_c.1975" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.1975_0" to="eb_c.1975" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.1975_0" to="eb_c.1975" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.1975_0" to="eb_c.1975" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.198_0" to="eb_c.198" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.198_0" to="eb_c.198" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.198_0" to="eb_c.198" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.198_0" to="eb_c.198" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2025_0" to="eb_c.2025" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2025_0" to="eb_c.2025" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2025_0" to="eb_c.2025" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2025_0" to="eb_c.2025" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2074_0" to="eb_c.2074" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2074_0" to="eb_c.2074" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2074_0" to="eb_c.2074" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2074_0" to="eb_c.2074" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2124_0" to="eb_c.2124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2124_0" to="eb_c.2124" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2124_0" to="eb_c.2124" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2124_0" to="eb_c.2124" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2173_0" to="eb_c.2173" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2173_0" to="eb_c.2173" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2173_0" to="eb_c.2173" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2173_0" to="eb_c.2173" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2222_0" to="eb_c.2222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2222_0" to="eb_c.2222" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2222_0" to="eb_c.2222" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2222_0" to="eb_c.2222" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2272_0" to="eb_c.2272" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2272_0" to="eb_c.2272" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2272_0" to="eb_c.2272" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2272_0" to="eb_c.2272" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2321_0" to="eb_c.2321" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2321_0" to="eb_c.2321" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2321_0" to="eb_c.2321" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2321_0" to="eb_c.2321" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2370_0" to="eb_c.2370" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2370_0" to="eb_c.2370" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2370_0" to="eb_c.2370" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2370_0" to="eb_c.2370" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2420_0" to="eb_c.2420" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2420_0" to="eb_c.2420" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2420_0" to="eb_c.2420" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2420_0" to="eb_c.2420" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2469_0" to="eb_c.2469" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2469_0" to="eb_c.2469" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2469_0" to="eb_c.2469" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2469_0" to="eb_c.2469" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.247_0" to="eb_c.247" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.247_0" to="eb_c.247" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.247_0" to="eb_c.247" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.247_0" to="eb_c.247" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2519_0" to="eb_c.2519" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2519_0" to="eb_c.2519" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2519_0" to="eb_c.2519" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2519_0" to="eb_c.2519" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2568_0" to="eb_c.2568" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2568_0" to="eb_c.2568" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2568_0" to="eb_c.2568" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2568_0" to="eb_c.2568" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2617_0" to="eb_c.2617" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2617_0" to="eb_c.2617" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2617_0" to="eb_c.2617" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2617_0" to="eb_c.2617" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2667_0" to="eb_c.2667" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2667_0" to="eb_c.2667" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2667_0" to="eb_c.2667" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2667_0" to="eb_c.2667" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2716_0" to="eb_c.2716" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2716_0" to="eb_c.2716" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2716_0" to="eb_c.2716" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2716_0" to="eb_c.2716" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2766_0" to="eb_c.2766" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2766_0" to="eb_c.2766" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2766_0" to="eb_c.2766" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2766_0" to="eb_c.2766" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2815_0" to="eb_c.2815" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2815_0" to="eb_c.2815" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2815_0" to="eb_c.2815" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2815_0" to="eb_c.2815" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.2864_0" to="eb_c.2864" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.2864_0" to="eb_c.2864" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.2864_0" to="eb_c.2864" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.2864_0" to="eb_c.2864" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.296_0" to="eb_c.296" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.296_0" to="eb_c.296" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.296_0" to="eb_c.296" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.296_0" to="eb_c.296" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.346_0" to="eb_c.346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.346_0" to="eb_c.346" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.346_0" to="eb_c.346" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.346_0" to="eb_c.346" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.395_0" to="eb_c.395" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.395_0" to="eb_c.395" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.395_0" to="eb_c.395" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.395_0" to="eb_c.395" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.444_0" to="eb_c.444" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.444_0" to="eb_c.444" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.444_0" to="eb_c.444" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.444_0" to="eb_c.444" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.49_0" to="eb_c.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.49_0" to="eb_c.49" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.49_0" to="eb_c.49" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.49_0" to="eb_c.49" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.494_0" to="eb_c.494" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.494_0" to="eb_c.494" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.494_0" to="eb_c.494" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.494_0" to="eb_c.494" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.543_0" to="eb_c.543" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.543_0" to="eb_c.543" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.543_0" to="eb_c.543" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.543_0" to="eb_c.543" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.593_0" to="eb_c.593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.593_0" to="eb_c.593" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.593_0" to="eb_c.593" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.593_0" to="eb_c.593" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.642_0" to="eb_c.642" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.642_0" to="eb_c.642" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.642_0" to="eb_c.642" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.642_0" to="eb_c.642" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.691_0" to="eb_c.691" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.691_0" to="eb_c.691" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.691_0" to="eb_c.691" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.691_0" to="eb_c.691" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.741_0" to="eb_c.741" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.741_0" to="eb_c.741" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.741_0" to="eb_c.741" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.741_0" to="eb_c.741" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.790_0" to="eb_c.790" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.790_0" to="eb_c.790" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.790_0" to="eb_c.790" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.790_0" to="eb_c.790" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.840_0" to="eb_c.840" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.840_0" to="eb_c.840" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.840_0" to="eb_c.840" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.840_0" to="eb_c.840" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.889_0" to="eb_c.889" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.889_0" to="eb_c.889" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.889_0" to="eb_c.889" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.889_0" to="eb_c.889" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.938_0" to="eb_c.938" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.938_0" to="eb_c.938" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.938_0" to="eb_c.938" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.938_0" to="eb_c.938" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.988_0" to="eb_c.988" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.988_0" to="eb_c.988" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.988_0" to="eb_c.988" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.988_0" to="eb_c.988" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_c.99_0" to="eb_c.99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_c.99_0" to="eb_c.99" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_c.99_0" to="eb_c.99" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_c.99_0" to="eb_c.99" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_entry.130_0" to="eb_entry.130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_entry.43_0" to="eb_entry.43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_entry.87_0" to="eb_entry.87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_exit.137_0" to="eb_exit.137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_exit.46_0" to="eb_exit.46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_exit.91_0" to="eb_exit.91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_off_0" to="eb_exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_off_1" to="eb_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_off_1" to="eb_b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_off_1" to="eb_b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_off_1" to="eb_b" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":eb_on_0" to="eb_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_on_0" to="eb_c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_on_2" to="eb_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eb_on_2" to="eb_c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eb_on_2" to="eb_c" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eb_on_2" to="eb_c" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":n1_0" to="n12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1" to="n13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2" to="n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3" to="n13" fromLane="0" toLane="0" via=":n1_4_0" dir="l" state="m"/>
    <connection from=":n1_4" to="n13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12.40_0" to="n12.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12.40_1" to="-n12.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12.80_0" to="n12.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12.80_1" to="-n12.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13.100_0" to="-n13.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13.100_1" to="n13.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13.50_0" to="-n13.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13.50_1" to="n13.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="wb_entry" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1" to="-n12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2" to="n24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3" to="wb_entry" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24.100_0" to="-n24.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24.100_1" to="n24.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24.50_0" to="-n24.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24.50_1" to="n24.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="n34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1" to="-n13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n34.40_0" to="n34.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34.40_1" to="-n34.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34.80_0" to="n34.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34.80_1" to="-n34.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="-n24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_1" to="-n34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_0" to="s13" fromLane="0" toLane="0" via=":s1_4_0" dir="l" state="m"/>
    <connection from=":s1_4" to="s13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1_1" to="s12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_2" to="s13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_3" to="s12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s12.40_0" to="-s12.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s12.40_1" to="s12.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s12.80_0" to="-s12.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s12.80_1" to="s12.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s13.100_0" to="s13.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s13.100_1" to="-s13.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s13.50_0" to="s13.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s13.50_1" to="-s13.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_0" to="eb_entry" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_1" to="-s12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_2" to="s24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_3" to="eb_entry" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s24.100_0" to="s24.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s24.100_1" to="-s24.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s24.50_0" to="s24.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s24.50_1" to="-s24.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_0" to="s34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3_1" to="-s13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s34.40_0" to="-s34.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s34.40_1" to="s34.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s34.80_0" to="-s34.40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s34.80_1" to="s34.80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4_0" to="-s34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4_1" to="-s24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":wb_a.100_0" to="wb_a.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_a.100_0" to="wb_a.100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_a.100_0" to="wb_a.100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_a.100_0" to="wb_a.100" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_a.150_0" to="wb_a.150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_a.150_0" to="wb_a.150" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_a.150_0" to="wb_a.150" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_a.150_0" to="wb_a.150" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_a.50_0" to="wb_a.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_a.50_0" to="wb_a.50" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_a.50_0" to="wb_a.50" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_a.50_0" to="wb_a.50" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.100_0" to="wb_b.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.100_0" to="wb_b.100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.100_0" to="wb_b.100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.100_0" to="wb_b.100" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.150_0" to="wb_b.150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.150_0" to="wb_b.150" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.150_0" to="wb_b.150" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.150_0" to="wb_b.150" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.200_0" to="wb_b.200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.200_0" to="wb_b.200" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.200_0" to="wb_b.200" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.200_0" to="wb_b.200" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.250_0" to="wb_b.250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.250_0" to="wb_b.250" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.250_0" to="wb_b.250" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.250_0" to="wb_b.250" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.300_0" to="wb_b.300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.300_0" to="wb_b.300" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.300_0" to="wb_b.300" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.300_0" to="wb_b.300" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.350_0" to="wb_b.350" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.350_0" to="wb_b.350" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.350_0" to="wb_b.350" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.350_0" to="wb_b.350" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.400_0" to="wb_b.400" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.400_0" to="wb_b.400" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.400_0" to="wb_b.400" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.400_0" to="wb_b.400" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_b.50_0" to="wb_b.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_b.50_0" to="wb_b.50" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_b.50_0" to="wb_b.50" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_b.50_0" to="wb_b.50" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1037_0" to="wb_c.1037" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1037_0" to="wb_c.1037" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1037_0" to="wb_c.1037" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1037_0" to="wb_c.1037" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1087_0" to="wb_c.1087" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1087_0" to="wb_c.1087" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1087_0" to="wb_c.1087" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1087_0" to="wb_c.1087" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1136_0" to="wb_c.1136" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1136_0" to="wb_c.1136" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1136_0" to="wb_c.1136" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1136_0" to="wb_c.1136" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1185_0" to="wb_c.1185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1185_0" to="wb_c.1185" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1185_0" to="wb_c.1185" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1185_0" to="wb_c.1185" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1235_0" to="wb_c.1235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1235_0" to="wb_c.1235" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1235_0" to="wb_c.1235" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1235_0" to="wb_c.1235" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1284_0" to="wb_c.1284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1284_0" to="wb_c.1284" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1284_0" to="wb_c.1284" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1284_0" to="wb_c.1284" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1334_0" to="wb_c.1334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1334_0" to="wb_c.1334" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1334_0" to="wb_c.1334" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1334_0" to="wb_c.1334" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1383_0" to="wb_c.1383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1383_0" to="wb_c.1383" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1383_0" to="wb_c.1383" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1383_0" to="wb_c.1383" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1432_0" to="wb_c.1432" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1432_0" to="wb_c.1432" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1432_0" to="wb_c.1432" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1432_0" to="wb_c.1432" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.148_0" to="wb_c.148" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.148_0" to="wb_c.148" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.148_0" to="wb_c.148" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.148_0" to="wb_c.148" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1482_0" to="wb_c.1482" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1482_0" to="wb_c.1482" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1482_0" to="wb_c.1482" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1482_0" to="wb_c.1482" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1531_0" to="wb_c.1531" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1531_0" to="wb_c.1531" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1531_0" to="wb_c.1531" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1531_0" to="wb_c.1531" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1581_0" to="wb_c.1581" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1581_0" to="wb_c.1581" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1581_0" to="wb_c.1581" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1581_0" to="wb_c.1581" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1630_0" to="wb_c.1630" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1630_0" to="wb_c.1630" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1630_0" to="wb_c.1630" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1630_0" to="wb_c.1630" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1679_0" to="wb_c.1679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1679_0" to="wb_c.1679" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1679_0" to="wb_c.1679" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1679_0" to="wb_c.1679" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1729_0" to="wb_c.1729" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1729_0" to="wb_c.1729" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1729_0" to="wb_c.1729" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1729_0" to="wb_c.1729" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1778_0" to="wb_c.1778" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1778_0" to="wb_c.1778" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1778_0" to="wb_c.1778" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1778_0" to="wb_c.1778" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1828_0" to="wb_c.1828" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1828_0" to="wb_c.1828" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1828_0" to="wb_c.1828" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1828_0" to="wb_c.1828" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1877_0" to="wb_c.1877" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1877_0" to="wb_c.1877" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1877_0" to="wb_c.1877" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1877_0" to="wb_c.1877" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1926_0" to="wb_c.1926" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1926_0" to="wb_c.1926" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1926_0" to="wb_c.1926" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1926_0" to="wb_c.1926" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.1976_0" to="wb_c.1976" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.1976_0" to="wb_c.1976" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.1976_0" to="wb_c.1976" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.1976_0" to="wb_c.1976" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.198_0" to="wb_c.198" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.198_0" to="wb_c.198" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.198_0" to="wb_c.198" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.198_0" to="wb_c.198" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2025_0" to="wb_c.2025" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2025_0" to="wb_c.2025" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2025_0" to="wb_c.2025" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2025_0" to="wb_c.2025" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2075_0" to="wb_c.2075" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2075_0" to="wb_c.2075" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2075_0" to="wb_c.2075" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2075_0" to="wb_c.2075" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2124_0" to="wb_c.2124" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2124_0" to="wb_c.2124" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2124_0" to="wb_c.2124" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2124_0" to="wb_c.2124" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2173_0" to="wb_c.2173" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2173_0" to="wb_c.2173" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2173_0" to="wb_c.2173" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2173_0" to="wb_c.2173" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2223_0" to="wb_c.2223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2223_0" to="wb_c.2223" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2223_0" to="wb_c.2223" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2223_0" to="wb_c.2223" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2272_0" to="wb_c.2272" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2272_0" to="wb_c.2272" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2272_0" to="wb_c.2272" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2272_0" to="wb_c.2272" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2322_0" to="wb_c.2322" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2322_0" to="wb_c.2322" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2322_0" to="wb_c.2322" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2322_0" to="wb_c.2322" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2371_0" to="wb_c.2371" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2371_0" to="wb_c.2371" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2371_0" to="wb_c.2371" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2371_0" to="wb_c.2371" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2420_0" to="wb_c.2420" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2420_0" to="wb_c.2420" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2420_0" to="wb_c.2420" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2420_0" to="wb_c.2420" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.247_0" to="wb_c.247" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.247_0" to="wb_c.247" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.247_0" to="wb_c.247" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.247_0" to="wb_c.247" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2470_0" to="wb_c.2470" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2470_0" to="wb_c.2470" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2470_0" to="wb_c.2470" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2470_0" to="wb_c.2470" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2519_0" to="wb_c.2519" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2519_0" to="wb_c.2519" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2519_0" to="wb_c.2519" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2519_0" to="wb_c.2519" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2569_0" to="wb_c.2569" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2569_0" to="wb_c.2569" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2569_0" to="wb_c.2569" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2569_0" to="wb_c.2569" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2618_0" to="wb_c.2618" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2618_0" to="wb_c.2618" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2618_0" to="wb_c.2618" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2618_0" to="wb_c.2618" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2667_0" to="wb_c.2667" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2667_0" to="wb_c.2667" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2667_0" to="wb_c.2667" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2667_0" to="wb_c.2667" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2717_0" to="wb_c.2717" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2717_0" to="wb_c.2717" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2717_0" to="wb_c.2717" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2717_0" to="wb_c.2717" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2766_0" to="wb_c.2766" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2766_0" to="wb_c.2766" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2766_0" to="wb_c.2766" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2766_0" to="wb_c.2766" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2816_0" to="wb_c.2816" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2816_0" to="wb_c.2816" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2816_0" to="wb_c.2816" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2816_0" to="wb_c.2816" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2865_0" to="wb_c.2865" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2865_0" to="wb_c.2865" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2865_0" to="wb_c.2865" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2865_0" to="wb_c.2865" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.2914_0" to="wb_c.2914" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.2914_0" to="wb_c.2914" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.2914_0" to="wb_c.2914" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.2914_0" to="wb_c.2914" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.296_0" to="wb_c.296" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.296_0" to="wb_c.296" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.296_0" to="wb_c.296" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.296_0" to="wb_c.296" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.346_0" to="wb_c.346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.346_0" to="wb_c.346" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.346_0" to="wb_c.346" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.346_0" to="wb_c.346" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.395_0" to="wb_c.395" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.395_0" to="wb_c.395" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.395_0" to="wb_c.395" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.395_0" to="wb_c.395" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.445_0" to="wb_c.445" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.445_0" to="wb_c.445" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.445_0" to="wb_c.445" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.445_0" to="wb_c.445" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.49_0" to="wb_c.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.49_0" to="wb_c.49" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.49_0" to="wb_c.49" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.49_0" to="wb_c.49" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.494_0" to="wb_c.494" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.494_0" to="wb_c.494" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.494_0" to="wb_c.494" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.494_0" to="wb_c.494" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.543_0" to="wb_c.543" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.543_0" to="wb_c.543" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.543_0" to="wb_c.543" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.543_0" to="wb_c.543" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.593_0" to="wb_c.593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.593_0" to="wb_c.593" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.593_0" to="wb_c.593" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.593_0" to="wb_c.593" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.642_0" to="wb_c.642" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.642_0" to="wb_c.642" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.642_0" to="wb_c.642" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.642_0" to="wb_c.642" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.692_0" to="wb_c.692" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.692_0" to="wb_c.692" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.692_0" to="wb_c.692" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.692_0" to="wb_c.692" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.741_0" to="wb_c.741" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.741_0" to="wb_c.741" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.741_0" to="wb_c.741" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.741_0" to="wb_c.741" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.790_0" to="wb_c.790" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.790_0" to="wb_c.790" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.790_0" to="wb_c.790" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.790_0" to="wb_c.790" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.840_0" to="wb_c.840" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.840_0" to="wb_c.840" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.840_0" to="wb_c.840" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.840_0" to="wb_c.840" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.889_0" to="wb_c.889" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.889_0" to="wb_c.889" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.889_0" to="wb_c.889" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.889_0" to="wb_c.889" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.939_0" to="wb_c.939" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.939_0" to="wb_c.939" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.939_0" to="wb_c.939" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.939_0" to="wb_c.939" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.988_0" to="wb_c.988" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.988_0" to="wb_c.988" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.988_0" to="wb_c.988" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.988_0" to="wb_c.988" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_c.99_0" to="wb_c.99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_c.99_0" to="wb_c.99" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_c.99_0" to="wb_c.99" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_c.99_0" to="wb_c.99" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_entry.130_0" to="wb_entry.130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_entry.43_0" to="wb_entry.43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_entry.87_0" to="wb_entry.87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_exit.137_0" to="wb_exit.137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_exit.46_0" to="wb_exit.46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_exit.91_0" to="wb_exit.91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_off_0" to="wb_exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_off_1" to="wb_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_off_1" to="wb_b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_off_1" to="wb_b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_off_1" to="wb_b" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":wb_on_0" to="wb_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_on_0" to="wb_c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_on_2" to="wb_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wb_on_2" to="wb_c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wb_on_2" to="wb_c" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wb_on_2" to="wb_c" fromLane="3" toLane="3" dir="s" state="M"/>

</net>
