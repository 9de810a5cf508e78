<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T15:29:34.927783+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="bridges.nod.xml"/>
        <edge-files value="bridges.edg.xml"/>
    </input>

    <output>
        <write-license value="false"/>
        <output-file value="bridges.net.xml.y93ollvv.tmp"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,300.00" origBoundary="0.00,0.00,400.00,300.00" projParameter="!"/>

    <edge id=":Tb_0" function="internal">
        <lane id=":Tb_0_0" index="0" allow="passenger" speed="8.56" length="16.13" width="4.00" shape="198.00,12.00 197.38,7.63 195.50,4.50 192.38,2.62 188.00,2.00"/>
    </edge>
    <edge id=":Tb_1" function="internal">
        <lane id=":Tb_1_0" index="0" allow="passenger" speed="10.02" length="22.58" width="4.00" shape="198.00,12.00 198.88,5.88 201.50,1.50 205.88,-1.12 212.00,-2.00"/>
    </edge>
    <edge id=":Tb_2" function="internal">
        <lane id=":Tb_2_0" index="0" allow="passenger" speed="8.56" length="16.13" width="4.00" shape="212.00,2.00 207.62,2.62 204.50,4.50 202.62,7.63 202.00,12.00"/>
    </edge>
    <edge id=":Tb_3" function="internal">
        <lane id=":Tb_3_0" index="0" allow="passenger" speed="13.89" length="24.00" width="4.00" shape="212.00,2.00 188.00,2.00"/>
    </edge>
    <edge id=":Tb_4" function="internal">
        <lane id=":Tb_4_0" index="0" allow="passenger" speed="13.89" length="24.00" width="4.00" shape="188.00,-2.00 212.00,-2.00"/>
    </edge>
    <edge id=":Tb_5" function="internal">
        <lane id=":Tb_5_0" index="0" allow="passenger" speed="10.02" length="6.51" width="4.00" shape="188.00,-2.00 194.12,-1.12 194.40,-0.96"/>
    </edge>
    <edge id=":Tb_6" function="internal">
        <lane id=":Tb_6_0" index="0" allow="passenger" speed="10.02" length="16.07" width="4.00" shape="194.40,-0.96 198.50,1.50 201.12,5.88 202.00,12.00"/>
    </edge>
    <edge id=":Tt_0" function="internal">
        <lane id=":Tt_0_0" index="0" allow="passenger" speed="13.89" length="24.00" width="4.00" shape="212.00,302.00 188.00,302.00"/>
    </edge>
    <edge id=":Tt_1" function="internal">
        <lane id=":Tt_1_0" index="0" allow="passenger" speed="10.02" length="6.51" width="4.00" shape="212.00,302.00 205.88,301.12 205.60,300.96"/>
    </edge>
    <edge id=":Tt_6" function="internal">
        <lane id=":Tt_6_0" index="0" allow="passenger" speed="10.02" length="16.07" width="4.00" shape="205.60,300.96 201.50,298.50 198.88,294.12 198.00,288.00"/>
    </edge>
    <edge id=":Tt_2" function="internal">
        <lane id=":Tt_2_0" index="0" allow="passenger" speed="8.56" length="16.13" width="4.00" shape="202.00,288.00 202.62,292.38 204.50,295.50 207.62,297.38 212.00,298.00"/>
    </edge>
    <edge id=":Tt_3" function="internal">
        <lane id=":Tt_3_0" index="0" allow="passenger" speed="10.02" length="22.58" width="4.00" shape="202.00,288.00 201.12,294.12 198.50,298.50 194.12,301.12 188.00,302.00"/>
    </edge>
    <edge id=":Tt_4" function="internal">
        <lane id=":Tt_4_0" index="0" allow="passenger" speed="8.56" length="16.13" width="4.00" shape="188.00,298.00 192.38,297.38 195.50,295.50 197.38,292.38 198.00,288.00"/>
    </edge>
    <edge id=":Tt_5" function="internal">
        <lane id=":Tt_5_0" index="0" allow="passenger" speed="13.89" length="24.00" width="4.00" shape="188.00,298.00 212.00,298.00"/>
    </edge>
    <edge id=":east.147_0" function="internal">
        <lane id=":east.147_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="347.29,2.00 347.29,2.00"/>
    </edge>
    <edge id=":east.147_1" function="internal">
        <lane id=":east.147_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="347.29,-2.00 347.29,-2.00"/>
    </edge>
    <edge id=":east.196_0" function="internal">
        <lane id=":east.196_0_0" index="0" allow="passenger" speed="13.89" length="3.02" width="4.00" shape="394.21,5.83 393.60,5.18 393.13,4.79 392.61,4.46 391.85,3.98"/>
    </edge>
    <edge id=":east.196_1" function="internal">
        <lane id=":east.196_1_0" index="0" allow="passenger" speed="13.89" length="2.98" width="4.00" shape="394.50,0.94 395.23,1.44 395.71,1.82 396.16,2.22 396.83,2.80"/>
    </edge>
    <edge id=":east.245_0" function="internal">
        <lane id=":east.245_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="398.00,51.94 398.00,51.94"/>
    </edge>
    <edge id=":east.245_1" function="internal">
        <lane id=":east.245_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="402.00,51.94 402.00,51.94"/>
    </edge>
    <edge id=":east.295_0" function="internal">
        <lane id=":east.295_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="398.00,101.03,0.18 398.00,101.03,0.18"/>
    </edge>
    <edge id=":east.295_1" function="internal">
        <lane id=":east.295_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="402.00,101.03,0.18 402.00,101.03,0.18"/>
    </edge>
    <edge id=":east.344_0" function="internal">
        <lane id=":east.344_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="398.00,150.00,3.00 398.00,150.00,3.00"/>
    </edge>
    <edge id=":east.344_1" function="internal">
        <lane id=":east.344_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="402.00,150.00,3.00 402.00,150.00,3.00"/>
    </edge>
    <edge id=":east.393_0" function="internal">
        <lane id=":east.393_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="398.00,198.97,0.18 398.00,198.97,0.18"/>
    </edge>
    <edge id=":east.393_1" function="internal">
        <lane id=":east.393_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="402.00,198.97,0.18 402.00,198.97,0.18"/>
    </edge>
    <edge id=":east.442_0" function="internal">
        <lane id=":east.442_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="398.00,248.06 398.00,248.06"/>
    </edge>
    <edge id=":east.442_1" function="internal">
        <lane id=":east.442_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="402.00,248.06 402.00,248.06"/>
    </edge>
    <edge id=":east.49_0" function="internal">
        <lane id=":east.49_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="249.10,2.00 249.10,2.00"/>
    </edge>
    <edge id=":east.49_1" function="internal">
        <lane id=":east.49_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="249.10,-2.00 249.10,-2.00"/>
    </edge>
    <edge id=":east.491_0" function="internal">
        <lane id=":east.491_0_0" index="0" allow="passenger" speed="13.89" length="3.80" width="4.00" shape="397.21,296.82 396.45,297.65 395.87,298.15 395.22,298.59 394.28,299.21"/>
    </edge>
    <edge id=":east.491_1" function="internal">
        <lane id=":east.491_1_0" index="0" allow="passenger" speed="13.89" length="3.29" width="4.00" shape="391.63,296.17 392.45,295.64 393.03,295.29 393.55,294.87 394.21,294.17"/>
    </edge>
    <edge id=":east.540_0" function="internal">
        <lane id=":east.540_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="347.29,302.00 347.29,302.00"/>
    </edge>
    <edge id=":east.540_1" function="internal">
        <lane id=":east.540_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="347.29,298.00 347.29,298.00"/>
    </edge>
    <edge id=":east.589_0" function="internal">
        <lane id=":east.589_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="298.19,302.00 298.19,302.00"/>
    </edge>
    <edge id=":east.589_1" function="internal">
        <lane id=":east.589_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="298.19,298.00 298.19,298.00"/>
    </edge>
    <edge id=":east.638_0" function="internal">
        <lane id=":east.638_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="249.10,302.00 249.10,302.00"/>
    </edge>
    <edge id=":east.638_1" function="internal">
        <lane id=":east.638_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="249.10,298.00 249.10,298.00"/>
    </edge>
    <edge id=":east.98_0" function="internal">
        <lane id=":east.98_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="298.19,2.00 298.19,2.00"/>
    </edge>
    <edge id=":east.98_1" function="internal">
        <lane id=":east.98_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="298.19,-2.00 298.19,-2.00"/>
    </edge>
    <edge id=":mid.129_0" function="internal">
        <lane id=":mid.129_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="198.00,128.56,2.79 198.00,128.56,2.79"/>
    </edge>
    <edge id=":mid.129_1" function="internal">
        <lane id=":mid.129_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="202.00,128.56,2.79 202.00,128.56,2.79"/>
    </edge>
    <edge id=":mid.172_0" function="internal">
        <lane id=":mid.172_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="198.00,171.44,2.79 198.00,171.44,2.79"/>
    </edge>
    <edge id=":mid.172_1" function="internal">
        <lane id=":mid.172_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="202.00,171.44,2.79 202.00,171.44,2.79"/>
    </edge>
    <edge id=":mid.214_0" function="internal">
        <lane id=":mid.214_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="198.00,214.21 198.00,214.21"/>
    </edge>
    <edge id=":mid.214_1" function="internal">
        <lane id=":mid.214_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="202.00,214.21 202.00,214.21"/>
    </edge>
    <edge id=":mid.257_0" function="internal">
        <lane id=":mid.257_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="198.00,257.10 198.00,257.10"/>
    </edge>
    <edge id=":mid.257_1" function="internal">
        <lane id=":mid.257_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="202.00,257.10 202.00,257.10"/>
    </edge>
    <edge id=":mid.43_0" function="internal">
        <lane id=":mid.43_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="198.00,42.90 198.00,42.90"/>
    </edge>
    <edge id=":mid.43_1" function="internal">
        <lane id=":mid.43_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="202.00,42.90 202.00,42.90"/>
    </edge>
    <edge id=":mid.86_0" function="internal">
        <lane id=":mid.86_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="198.00,85.79 198.00,85.79"/>
    </edge>
    <edge id=":mid.86_1" function="internal">
        <lane id=":mid.86_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="202.00,85.79 202.00,85.79"/>
    </edge>
    <edge id=":west.147_0" function="internal">
        <lane id=":west.147_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="52.71,2.00 52.71,2.00"/>
    </edge>
    <edge id=":west.147_1" function="internal">
        <lane id=":west.147_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="52.71,-2.00 52.71,-2.00"/>
    </edge>
    <edge id=":west.196_0" function="internal">
        <lane id=":west.196_0_0" index="0" allow="passenger" speed="13.89" length="3.29" width="4.00" shape="8.37,3.83 7.55,4.36 6.97,4.71 6.45,5.13 5.79,5.83"/>
    </edge>
    <edge id=":west.196_1" function="internal">
        <lane id=":west.196_1_0" index="0" allow="passenger" speed="13.89" length="3.80" width="4.00" shape="2.79,3.18 3.55,2.35 4.13,1.85 4.78,1.41 5.72,0.79"/>
    </edge>
    <edge id=":west.245_0" function="internal">
        <lane id=":west.245_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="-2.00,51.94 -2.00,51.94"/>
    </edge>
    <edge id=":west.245_1" function="internal">
        <lane id=":west.245_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="2.00,51.94 2.00,51.94"/>
    </edge>
    <edge id=":west.295_0" function="internal">
        <lane id=":west.295_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="-2.00,101.03,0.18 -2.00,101.03,0.18"/>
    </edge>
    <edge id=":west.295_1" function="internal">
        <lane id=":west.295_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="2.00,101.03,0.18 2.00,101.03,0.18"/>
    </edge>
    <edge id=":west.344_0" function="internal">
        <lane id=":west.344_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="-2.00,150.00,3.00 -2.00,150.00,3.00"/>
    </edge>
    <edge id=":west.344_1" function="internal">
        <lane id=":west.344_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="2.00,150.00,3.00 2.00,150.00,3.00"/>
    </edge>
    <edge id=":west.393_0" function="internal">
        <lane id=":west.393_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="-2.00,198.97,0.18 -2.00,198.97,0.18"/>
    </edge>
    <edge id=":west.393_1" function="internal">
        <lane id=":west.393_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="2.00,198.97,0.18 2.00,198.97,0.18"/>
    </edge>
    <edge id=":west.442_0" function="internal">
        <lane id=":west.442_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="-2.00,248.06 -2.00,248.06"/>
    </edge>
    <edge id=":west.442_1" function="internal">
        <lane id=":west.442_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="2.00,248.06 2.00,248.06"/>
    </edge>
    <edge id=":west.49_0" function="internal">
        <lane id=":west.49_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="150.90,2.00 150.90,2.00"/>
    </edge>
    <edge id=":west.49_1" function="internal">
        <lane id=":west.49_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="150.90,-2.00 150.90,-2.00"/>
    </edge>
    <edge id=":west.491_0" function="internal">
        <lane id=":west.491_0_0" index="0" allow="passenger" speed="13.89" length="2.98" width="4.00" shape="5.50,299.06 4.77,298.56 4.29,298.18 3.84,297.78 3.17,297.20"/>
    </edge>
    <edge id=":west.491_1" function="internal">
        <lane id=":west.491_1_0" index="0" allow="passenger" speed="13.89" length="3.02" width="4.00" shape="5.79,294.17 6.40,294.82 6.87,295.21 7.39,295.54 8.15,296.02"/>
    </edge>
    <edge id=":west.540_0" function="internal">
        <lane id=":west.540_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="52.71,302.00 52.71,302.00"/>
    </edge>
    <edge id=":west.540_1" function="internal">
        <lane id=":west.540_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="52.71,298.00 52.71,298.00"/>
    </edge>
    <edge id=":west.589_0" function="internal">
        <lane id=":west.589_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="101.81,302.00 101.81,302.00"/>
    </edge>
    <edge id=":west.589_1" function="internal">
        <lane id=":west.589_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="101.81,298.00 101.81,298.00"/>
    </edge>
    <edge id=":west.638_0" function="internal">
        <lane id=":west.638_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="150.90,302.00 150.90,302.00"/>
    </edge>
    <edge id=":west.638_1" function="internal">
        <lane id=":west.638_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="150.90,298.00 150.90,298.00"/>
    </edge>
    <edge id=":west.98_0" function="internal">
        <lane id=":west.98_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="101.81,2.00 101.81,2.00"/>
    </edge>
    <edge id=":west.98_1" function="internal">
        <lane id=":west.98_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="4.00" shape="101.81,-2.00 101.81,-2.00"/>
    </edge>

    <edge id="-east" from="Tt" to="east.638" priority="5">
        <lane id="-east_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="212.00,298.00 249.10,298.00"/>
    </edge>
    <edge id="-east.147" from="east.540" to="east.491" priority="5" shape="347.29,300.00 385.00,300.00 386.96,299.87 388.88,299.49 390.74,298.86 392.50,297.99 394.13,296.90 395.32,295.86">
        <lane id="-east.147_0" index="0" allow="passenger" speed="13.89" length="44.67" width="4.00" shape="347.29,298.00 384.93,298.00 386.70,297.88 388.36,297.55 389.97,297.01 391.50,296.25 391.63,296.17"/>
    </edge>
    <edge id="-east.196" from="east.491" to="east.442" priority="5" shape="395.32,295.86 395.61,295.61 396.90,294.13 397.99,292.50 398.86,290.74 399.49,288.88 399.87,286.96 400.00,285.00 400.00,248.06">
        <lane id="-east.196_0" index="0" allow="passenger" speed="13.89" length="47.11" width="4.00" shape="394.21,294.17 395.31,292.91 396.25,291.50 397.01,289.97 397.55,288.36 397.88,286.70 398.00,284.93 398.00,248.06"/>
    </edge>
    <edge id="-east.245" from="east.442" to="east.393" priority="5" shape="400.00,248.06 400.00,204.78 400.00,202.83,0.03 400.00,200.87,0.09 400.00,198.97,0.18">
        <lane id="-east.245_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="398.00,248.06 398.00,204.78 398.00,202.83,0.03 398.00,200.87,0.09 398.00,198.97,0.18"/>
    </edge>
    <edge id="-east.295" from="east.393" to="east.344" priority="5" shape="400.00,198.97,0.18 400.00,196.96,0.32 400.00,195.00,0.47 400.00,193.04,0.64 400.00,189.13,1.04 400.00,181.30,1.91 400.00,177.39,2.32 400.00,175.44,2.49 400.00,173.48,2.65 400.00,171.52,2.79 400.00,169.56,2.89 400.00,167.61,2.96 400.00,165.65,3.00 400.00,150.00,3.00">
        <lane id="-east.295_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="398.00,198.97,0.18 398.00,196.96,0.32 398.00,195.00,0.47 398.00,193.04,0.64 398.00,189.13,1.04 398.00,181.30,1.91 398.00,177.39,2.32 398.00,175.44,2.49 398.00,173.48,2.65 398.00,171.52,2.79 398.00,169.56,2.89 398.00,167.61,2.96 398.00,165.65,3.00 398.00,150.00,3.00"/>
    </edge>
    <edge id="-east.344" from="east.344" to="east.295" priority="5" shape="400.00,150.00,3.00 400.00,134.35,3.00 400.00,132.39,2.96 400.00,130.44,2.89 400.00,128.48,2.79 400.00,126.52,2.65 400.00,124.56,2.49 400.00,122.61,2.32 400.00,118.70,1.91 400.00,110.87,1.04 400.00,106.96,0.64 400.00,105.00,0.47 400.00,103.04,0.32 400.00,101.03,0.18">
        <lane id="-east.344_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="398.00,150.00,3.00 398.00,134.35,3.00 398.00,132.39,2.96 398.00,130.44,2.89 398.00,128.48,2.79 398.00,126.52,2.65 398.00,124.56,2.49 398.00,122.61,2.32 398.00,118.70,1.91 398.00,110.87,1.04 398.00,106.96,0.64 398.00,105.00,0.47 398.00,103.04,0.32 398.00,101.03,0.18"/>
    </edge>
    <edge id="-east.393" from="east.295" to="east.245" priority="5" shape="400.00,101.03,0.18 400.00,99.13,0.09 400.00,97.17,0.03 400.00,95.22 400.00,51.94">
        <lane id="-east.393_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="398.00,101.03,0.18 398.00,99.13,0.09 398.00,97.17,0.03 398.00,95.22 398.00,51.94"/>
    </edge>
    <edge id="-east.442" from="east.245" to="east.196" priority="5" shape="400.00,51.94 400.00,15.00 399.87,13.04 399.49,11.12 398.86,9.26 397.99,7.50 396.90,5.87 395.61,4.39 395.32,4.14">
        <lane id="-east.442_0" index="0" allow="passenger" speed="13.89" length="47.11" width="4.00" shape="398.00,51.94 398.00,15.07 397.88,13.30 397.55,11.64 397.01,10.03 396.25,8.50 395.31,7.09 394.21,5.83"/>
    </edge>
    <edge id="-east.49" from="east.638" to="east.589" priority="5">
        <lane id="-east.49_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="249.10,298.00 298.19,298.00"/>
    </edge>
    <edge id="-east.491" from="east.196" to="east.147" priority="5" shape="395.32,4.14 394.13,3.10 392.50,2.01 390.74,1.14 388.88,0.51 386.96,0.13 385.00,0.00 347.29,0.00">
        <lane id="-east.491_0" index="0" allow="passenger" speed="13.89" length="44.93" width="4.00" shape="391.85,3.98 391.50,3.75 389.97,2.99 388.36,2.45 386.70,2.12 384.93,2.00 347.29,2.00"/>
    </edge>
    <edge id="-east.540" from="east.147" to="east.98" priority="5">
        <lane id="-east.540_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="347.29,2.00 298.19,2.00"/>
    </edge>
    <edge id="-east.589" from="east.98" to="east.49" priority="5">
        <lane id="-east.589_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="298.19,2.00 249.10,2.00"/>
    </edge>
    <edge id="-east.638" from="east.49" to="Tb" priority="5">
        <lane id="-east.638_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="249.10,2.00 212.00,2.00"/>
    </edge>
    <edge id="-east.98" from="east.589" to="east.540" priority="5">
        <lane id="-east.98_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="298.19,298.00 347.29,298.00"/>
    </edge>
    <edge id="-mid" from="Tt" to="mid.257" priority="5">
        <lane id="-mid_0" index="0" allow="passenger" speed="13.89" length="30.90" width="4.00" shape="198.00,288.00 198.00,257.10"/>
    </edge>
    <edge id="-mid.129" from="mid.172" to="mid.129" priority="5" shape="200.00,171.44,2.79 200.00,170.00,2.87 200.00,168.00,2.95 200.00,166.00,2.99 200.00,164.00,3.00 200.00,134.00,2.99 200.00,132.00,2.95 200.00,130.00,2.87 200.00,128.56,2.79">
        <lane id="-mid.129_0" index="0" allow="passenger" speed="13.89" length="42.89" width="4.00" shape="198.00,171.44,2.79 198.00,170.00,2.87 198.00,168.00,2.95 198.00,166.00,2.99 198.00,164.00,3.00 198.00,134.00,2.99 198.00,132.00,2.95 198.00,130.00,2.87 198.00,128.56,2.79"/>
    </edge>
    <edge id="-mid.172" from="mid.129" to="mid.86" priority="5" shape="200.00,128.56,2.79 200.00,126.00,2.61 200.00,124.00,2.44 200.00,122.00,2.26 200.00,118.00,1.84 200.00,112.00,1.16 200.00,108.00,0.74 200.00,106.00,0.56 200.00,104.00,0.39 200.00,102.00,0.24 200.00,100.00,0.13 200.00,98.00,0.05 200.00,96.00,0.01 200.00,85.79">
        <lane id="-mid.172_0" index="0" allow="passenger" speed="13.89" length="42.90" width="4.00" shape="198.00,128.56,2.79 198.00,126.00,2.61 198.00,124.00,2.44 198.00,122.00,2.26 198.00,118.00,1.84 198.00,112.00,1.16 198.00,108.00,0.74 198.00,106.00,0.56 198.00,104.00,0.39 198.00,102.00,0.24 198.00,100.00,0.13 198.00,98.00,0.05 198.00,96.00,0.01 198.00,85.79"/>
    </edge>
    <edge id="-mid.214" from="mid.86" to="mid.43" priority="5">
        <lane id="-mid.214_0" index="0" allow="passenger" speed="13.89" length="42.89" width="4.00" shape="198.00,85.79 198.00,42.90"/>
    </edge>
    <edge id="-mid.257" from="mid.43" to="Tb" priority="5">
        <lane id="-mid.257_0" index="0" allow="passenger" speed="13.89" length="30.90" width="4.00" shape="198.00,42.90 198.00,12.00"/>
    </edge>
    <edge id="-mid.43" from="mid.257" to="mid.214" priority="5">
        <lane id="-mid.43_0" index="0" allow="passenger" speed="13.89" length="42.89" width="4.00" shape="198.00,257.10 198.00,214.21"/>
    </edge>
    <edge id="-mid.86" from="mid.214" to="mid.172" priority="5" shape="200.00,214.21 200.00,204.00,0.01 200.00,202.00,0.05 200.00,200.00,0.13 200.00,198.00,0.24 200.00,196.00,0.39 200.00,194.00,0.56 200.00,192.00,0.74 200.00,190.00,0.95 200.00,182.00,1.84 200.00,178.00,2.26 200.00,176.00,2.44 200.00,174.00,2.61 200.00,171.44,2.79">
        <lane id="-mid.86_0" index="0" allow="passenger" speed="13.89" length="42.90" width="4.00" shape="198.00,214.21 198.00,204.00,0.01 198.00,202.00,0.05 198.00,200.00,0.13 198.00,198.00,0.24 198.00,196.00,0.39 198.00,194.00,0.56 198.00,192.00,0.74 198.00,190.00,0.95 198.00,182.00,1.84 198.00,178.00,2.26 198.00,176.00,2.44 198.00,174.00,2.61 198.00,171.44,2.79"/>
    </edge>
    <edge id="-west" from="Tt" to="west.638" priority="5">
        <lane id="-west_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="188.00,302.00 150.90,302.00"/>
    </edge>
    <edge id="-west.147" from="west.540" to="west.491" priority="5" shape="52.71,300.00 15.00,300.00 13.04,299.87 11.12,299.49 9.26,298.86 7.50,297.99 5.87,296.90 4.68,295.86">
        <lane id="-west.147_0" index="0" allow="passenger" speed="13.89" length="47.81" width="4.00" shape="52.71,302.00 14.93,302.00 12.78,301.86 10.60,301.43 8.49,300.71 6.50,299.73 5.50,299.06"/>
    </edge>
    <edge id="-west.196" from="west.491" to="west.442" priority="5" shape="4.68,295.86 4.39,295.61 3.10,294.13 2.01,292.50 1.14,290.74 0.51,288.88 0.13,286.96 0.00,285.00 0.00,248.06">
        <lane id="-west.196_0" index="0" allow="passenger" speed="13.89" length="50.55" width="4.00" shape="3.17,297.20 2.98,297.03 1.51,295.35 0.27,293.50 -0.71,291.51 -1.43,289.40 -1.86,287.22 -2.00,285.07 -2.00,248.06"/>
    </edge>
    <edge id="-west.245" from="west.442" to="west.393" priority="5" shape="0.00,248.06 0.00,204.78 0.00,202.83,0.03 0.00,200.87,0.09 0.00,198.97,0.18">
        <lane id="-west.245_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="-2.00,248.06 -2.00,204.78 -2.00,202.83,0.03 -2.00,200.87,0.09 -2.00,198.97,0.18"/>
    </edge>
    <edge id="-west.295" from="west.393" to="west.344" priority="5" shape="0.00,198.97,0.18 0.00,196.96,0.32 0.00,195.00,0.47 0.00,193.04,0.64 0.00,189.13,1.04 0.00,181.30,1.91 0.00,177.39,2.32 0.00,175.44,2.49 0.00,173.48,2.65 0.00,171.52,2.79 0.00,169.56,2.89 0.00,167.61,2.96 0.00,165.65,3.00 0.00,150.00,3.00">
        <lane id="-west.295_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="-2.00,198.97,0.18 -2.00,196.96,0.32 -2.00,195.00,0.47 -2.00,193.04,0.64 -2.00,189.13,1.04 -2.00,181.30,1.91 -2.00,177.39,2.32 -2.00,175.44,2.49 -2.00,173.48,2.65 -2.00,171.52,2.79 -2.00,169.56,2.89 -2.00,167.61,2.96 -2.00,165.65,3.00 -2.00,150.00,3.00"/>
    </edge>
    <edge id="-west.344" from="west.344" to="west.295" priority="5" shape="0.00,150.00,3.00 0.00,134.35,3.00 0.00,132.39,2.96 0.00,130.44,2.89 0.00,128.48,2.79 0.00,126.52,2.65 0.00,124.56,2.49 0.00,122.61,2.32 0.00,118.70,1.91 0.00,110.87,1.04 0.00,106.96,0.64 0.00,105.00,0.47 0.00,103.04,0.32 0.00,101.03,0.18">
        <lane id="-west.344_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="-2.00,150.00,3.00 -2.00,134.35,3.00 -2.00,132.39,2.96 -2.00,130.44,2.89 -2.00,128.48,2.79 -2.00,126.52,2.65 -2.00,124.56,2.49 -2.00,122.61,2.32 -2.00,118.70,1.91 -2.00,110.87,1.04 -2.00,106.96,0.64 -2.00,105.00,0.47 -2.00,103.04,0.32 -2.00,101.03,0.18"/>
    </edge>
    <edge id="-west.393" from="west.295" to="west.245" priority="5" shape="0.00,101.03,0.18 0.00,99.13,0.09 0.00,97.17,0.03 0.00,95.22 0.00,51.94">
        <lane id="-west.393_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="-2.00,101.03,0.18 -2.00,99.13,0.09 -2.00,97.17,0.03 -2.00,95.22 -2.00,51.94"/>
    </edge>
    <edge id="-west.442" from="west.245" to="west.196" priority="5" shape="0.00,51.94 0.00,15.00 0.13,13.04 0.51,11.12 1.14,9.26 2.01,7.50 3.10,5.87 4.39,4.39 4.68,4.14">
        <lane id="-west.442_0" index="0" allow="passenger" speed="13.89" length="50.01" width="4.00" shape="-2.00,51.94 -2.00,14.93 -1.86,12.78 -1.43,10.60 -0.71,8.49 0.27,6.50 1.51,4.65 2.79,3.18"/>
    </edge>
    <edge id="-west.49" from="west.638" to="west.589" priority="5">
        <lane id="-west.49_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="150.90,302.00 101.81,302.00"/>
    </edge>
    <edge id="-west.491" from="west.196" to="west.147" priority="5" shape="4.68,4.14 5.87,3.10 7.50,2.01 9.26,1.14 11.12,0.51 13.04,0.13 15.00,0.00 52.71,0.00">
        <lane id="-west.491_0" index="0" allow="passenger" speed="13.89" length="47.54" width="4.00" shape="5.72,0.79 6.50,0.27 8.49,-0.71 10.60,-1.43 12.78,-1.86 14.93,-2.00 52.71,-2.00"/>
    </edge>
    <edge id="-west.540" from="west.147" to="west.98" priority="5">
        <lane id="-west.540_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="52.71,-2.00 101.81,-2.00"/>
    </edge>
    <edge id="-west.589" from="west.98" to="west.49" priority="5">
        <lane id="-west.589_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="101.81,-2.00 150.90,-2.00"/>
    </edge>
    <edge id="-west.638" from="west.49" to="Tb" priority="5">
        <lane id="-west.638_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="150.90,-2.00 188.00,-2.00"/>
    </edge>
    <edge id="-west.98" from="west.589" to="west.540" priority="5">
        <lane id="-west.98_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="101.81,302.00 52.71,302.00"/>
    </edge>
    <edge id="east" from="Tb" to="east.49" priority="5">
        <lane id="east_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="212.00,-2.00 249.10,-2.00"/>
    </edge>
    <edge id="east.147" from="east.147" to="east.196" priority="5" shape="347.29,0.00 385.00,0.00 386.96,0.13 388.88,0.51 390.74,1.14 392.50,2.01 394.13,3.10 395.32,4.14">
        <lane id="east.147_0" index="0" allow="passenger" speed="13.89" length="47.81" width="4.00" shape="347.29,-2.00 385.07,-2.00 387.22,-1.86 389.40,-1.43 391.51,-0.71 393.50,0.27 394.50,0.94"/>
    </edge>
    <edge id="east.196" from="east.196" to="east.245" priority="5" shape="395.32,4.14 395.61,4.39 396.90,5.87 397.99,7.50 398.86,9.26 399.49,11.12 399.87,13.04 400.00,15.00 400.00,51.94">
        <lane id="east.196_0" index="0" allow="passenger" speed="13.89" length="50.55" width="4.00" shape="396.83,2.80 397.02,2.97 398.49,4.65 399.73,6.50 400.71,8.49 401.43,10.60 401.86,12.78 402.00,14.93 402.00,51.94"/>
    </edge>
    <edge id="east.245" from="east.245" to="east.295" priority="5" shape="400.00,51.94 400.00,95.22 400.00,97.17,0.03 400.00,99.13,0.09 400.00,101.03,0.18">
        <lane id="east.245_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="402.00,51.94 402.00,95.22 402.00,97.17,0.03 402.00,99.13,0.09 402.00,101.03,0.18"/>
    </edge>
    <edge id="east.295" from="east.295" to="east.344" priority="5" shape="400.00,101.03,0.18 400.00,103.04,0.32 400.00,105.00,0.47 400.00,106.96,0.64 400.00,110.87,1.04 400.00,118.70,1.91 400.00,122.61,2.32 400.00,124.56,2.49 400.00,126.52,2.65 400.00,128.48,2.79 400.00,130.44,2.89 400.00,132.39,2.96 400.00,134.35,3.00 400.00,150.00,3.00">
        <lane id="east.295_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="402.00,101.03,0.18 402.00,103.04,0.32 402.00,105.00,0.47 402.00,106.96,0.64 402.00,110.87,1.04 402.00,118.70,1.91 402.00,122.61,2.32 402.00,124.56,2.49 402.00,126.52,2.65 402.00,128.48,2.79 402.00,130.44,2.89 402.00,132.39,2.96 402.00,134.35,3.00 402.00,150.00,3.00"/>
    </edge>
    <edge id="east.344" from="east.344" to="east.393" priority="5" shape="400.00,150.00,3.00 400.00,165.65,3.00 400.00,167.61,2.96 400.00,169.56,2.89 400.00,171.52,2.79 400.00,173.48,2.65 400.00,175.44,2.49 400.00,177.39,2.32 400.00,181.30,1.91 400.00,189.13,1.04 400.00,193.04,0.64 400.00,195.00,0.47 400.00,196.96,0.32 400.00,198.97,0.18">
        <lane id="east.344_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="402.00,150.00,3.00 402.00,165.65,3.00 402.00,167.61,2.96 402.00,169.56,2.89 402.00,171.52,2.79 402.00,173.48,2.65 402.00,175.44,2.49 402.00,177.39,2.32 402.00,181.30,1.91 402.00,189.13,1.04 402.00,193.04,0.64 402.00,195.00,0.47 402.00,196.96,0.32 402.00,198.97,0.18"/>
    </edge>
    <edge id="east.393" from="east.393" to="east.442" priority="5" shape="400.00,198.97,0.18 400.00,200.87,0.09 400.00,202.83,0.03 400.00,204.78 400.00,248.06">
        <lane id="east.393_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="402.00,198.97,0.18 402.00,200.87,0.09 402.00,202.83,0.03 402.00,204.78 402.00,248.06"/>
    </edge>
    <edge id="east.442" from="east.442" to="east.491" priority="5" shape="400.00,248.06 400.00,285.00 399.87,286.96 399.49,288.88 398.86,290.74 397.99,292.50 396.90,294.13 395.61,295.61 395.32,295.86">
        <lane id="east.442_0" index="0" allow="passenger" speed="13.89" length="50.01" width="4.00" shape="402.00,248.06 402.00,285.07 401.86,287.22 401.43,289.40 400.71,291.51 399.73,293.50 398.49,295.35 397.21,296.82"/>
    </edge>
    <edge id="east.49" from="east.49" to="east.98" priority="5">
        <lane id="east.49_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="249.10,-2.00 298.19,-2.00"/>
    </edge>
    <edge id="east.491" from="east.491" to="east.540" priority="5" shape="395.32,295.86 394.13,296.90 392.50,297.99 390.74,298.86 388.88,299.49 386.96,299.87 385.00,300.00 347.29,300.00">
        <lane id="east.491_0" index="0" allow="passenger" speed="13.89" length="47.54" width="4.00" shape="394.28,299.21 393.50,299.73 391.51,300.71 389.40,301.43 387.22,301.86 385.07,302.00 347.29,302.00"/>
    </edge>
    <edge id="east.540" from="east.540" to="east.589" priority="5">
        <lane id="east.540_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="347.29,302.00 298.19,302.00"/>
    </edge>
    <edge id="east.589" from="east.589" to="east.638" priority="5">
        <lane id="east.589_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="298.19,302.00 249.10,302.00"/>
    </edge>
    <edge id="east.638" from="east.638" to="Tt" priority="5">
        <lane id="east.638_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="249.10,302.00 212.00,302.00"/>
    </edge>
    <edge id="east.98" from="east.98" to="east.147" priority="5">
        <lane id="east.98_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="298.19,-2.00 347.29,-2.00"/>
    </edge>
    <edge id="mid" from="Tb" to="mid.43" priority="5">
        <lane id="mid_0" index="0" allow="passenger" speed="13.89" length="30.90" width="4.00" shape="202.00,12.00 202.00,42.90"/>
    </edge>
    <edge id="mid.129" from="mid.129" to="mid.172" priority="5" shape="200.00,128.56,2.79 200.00,130.00,2.87 200.00,132.00,2.95 200.00,134.00,2.99 200.00,164.00,3.00 200.00,166.00,2.99 200.00,168.00,2.95 200.00,170.00,2.87 200.00,171.44,2.79">
        <lane id="mid.129_0" index="0" allow="passenger" speed="13.89" length="42.89" width="4.00" shape="202.00,128.56,2.79 202.00,130.00,2.87 202.00,132.00,2.95 202.00,134.00,2.99 202.00,164.00,3.00 202.00,166.00,2.99 202.00,168.00,2.95 202.00,170.00,2.87 202.00,171.44,2.79"/>
    </edge>
    <edge id="mid.172" from="mid.172" to="mid.214" priority="5" shape="200.00,171.44,2.79 200.00,174.00,2.61 200.00,176.00,2.44 200.00,178.00,2.26 200.00,182.00,1.84 200.00,188.00,1.16 200.00,192.00,0.74 200.00,194.00,0.56 200.00,196.00,0.39 200.00,198.00,0.24 200.00,200.00,0.13 200.00,202.00,0.05 200.00,204.00,0.01 200.00,214.21">
        <lane id="mid.172_0" index="0" allow="passenger" speed="13.89" length="42.90" width="4.00" shape="202.00,171.44,2.79 202.00,174.00,2.61 202.00,176.00,2.44 202.00,178.00,2.26 202.00,182.00,1.84 202.00,188.00,1.16 202.00,192.00,0.74 202.00,194.00,0.56 202.00,196.00,0.39 202.00,198.00,0.24 202.00,200.00,0.13 202.00,202.00,0.05 202.00,204.00,0.01 202.00,214.21"/>
    </edge>
    <edge id="mid.214" from="mid.214" to="mid.257" priority="5">
        <lane id="mid.214_0" index="0" allow="passenger" speed="13.89" length="42.89" width="4.00" shape="202.00,214.21 202.00,257.10"/>
    </edge>
    <edge id="mid.257" from="mid.257" to="Tt" priority="5">
        <lane id="mid.257_0" index="0" allow="passenger" speed="13.89" length="30.90" width="4.00" shape="202.00,257.10 202.00,288.00"/>
    </edge>
    <edge id="mid.43" from="mid.43" to="mid.86" priority="5">
        <lane id="mid.43_0" index="0" allow="passenger" speed="13.89" length="42.89" width="4.00" shape="202.00,42.90 202.00,85.79"/>
    </edge>
    <edge id="mid.86" from="mid.86" to="mid.129" priority="5" shape="200.00,85.79 200.00,96.00,0.01 200.00,98.00,0.05 200.00,100.00,0.13 200.00,102.00,0.24 200.00,104.00,0.39 200.00,106.00,0.56 200.00,108.00,0.74 200.00,110.00,0.95 200.00,118.00,1.84 200.00,122.00,2.26 200.00,124.00,2.44 200.00,126.00,2.61 200.00,128.56,2.79">
        <lane id="mid.86_0" index="0" allow="passenger" speed="13.89" length="42.90" width="4.00" shape="202.00,85.79 202.00,96.00,0.01 202.00,98.00,0.05 202.00,100.00,0.13 202.00,102.00,0.24 202.00,104.00,0.39 202.00,106.00,0.56 202.00,108.00,0.74 202.00,110.00,0.95 202.00,118.00,1.84 202.00,122.00,2.26 202.00,124.00,2.44 202.00,126.00,2.61 202.00,128.56,2.79"/>
    </edge>
    <edge id="west" from="Tb" to="west.49" priority="5">
        <lane id="west_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="188.00,2.00 150.90,2.00"/>
    </edge>
    <edge id="west.147" from="west.147" to="west.196" priority="5" shape="52.71,0.00 15.00,0.00 13.04,0.13 11.12,0.51 9.26,1.14 7.50,2.01 5.87,3.10 4.68,4.14">
        <lane id="west.147_0" index="0" allow="passenger" speed="13.89" length="44.67" width="4.00" shape="52.71,2.00 15.07,2.00 13.30,2.12 11.64,2.45 10.03,2.99 8.50,3.75 8.37,3.83"/>
    </edge>
    <edge id="west.196" from="west.196" to="west.245" priority="5" shape="4.68,4.14 4.39,4.39 3.10,5.87 2.01,7.50 1.14,9.26 0.51,11.12 0.13,13.04 0.00,15.00 0.00,51.94">
        <lane id="west.196_0" index="0" allow="passenger" speed="13.89" length="47.11" width="4.00" shape="5.79,5.83 4.69,7.09 3.75,8.50 2.99,10.03 2.45,11.64 2.12,13.30 2.00,15.07 2.00,51.94"/>
    </edge>
    <edge id="west.245" from="west.245" to="west.295" priority="5" shape="0.00,51.94 0.00,95.22 0.00,97.17,0.03 0.00,99.13,0.09 0.00,101.03,0.18">
        <lane id="west.245_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="2.00,51.94 2.00,95.22 2.00,97.17,0.03 2.00,99.13,0.09 2.00,101.03,0.18"/>
    </edge>
    <edge id="west.295" from="west.295" to="west.344" priority="5" shape="0.00,101.03,0.18 0.00,103.04,0.32 0.00,105.00,0.47 0.00,106.96,0.64 0.00,110.87,1.04 0.00,118.70,1.91 0.00,122.61,2.32 0.00,124.56,2.49 0.00,126.52,2.65 0.00,128.48,2.79 0.00,130.44,2.89 0.00,132.39,2.96 0.00,134.35,3.00 0.00,150.00,3.00">
        <lane id="west.295_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="2.00,101.03,0.18 2.00,103.04,0.32 2.00,105.00,0.47 2.00,106.96,0.64 2.00,110.87,1.04 2.00,118.70,1.91 2.00,122.61,2.32 2.00,124.56,2.49 2.00,126.52,2.65 2.00,128.48,2.79 2.00,130.44,2.89 2.00,132.39,2.96 2.00,134.35,3.00 2.00,150.00,3.00"/>
    </edge>
    <edge id="west.344" from="west.344" to="west.393" priority="5" shape="0.00,150.00,3.00 0.00,165.65,3.00 0.00,167.61,2.96 0.00,169.56,2.89 0.00,171.52,2.79 0.00,173.48,2.65 0.00,175.44,2.49 0.00,177.39,2.32 0.00,181.30,1.91 0.00,189.13,1.04 0.00,193.04,0.64 0.00,195.00,0.47 0.00,196.96,0.32 0.00,198.97,0.18">
        <lane id="west.344_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="2.00,150.00,3.00 2.00,165.65,3.00 2.00,167.61,2.96 2.00,169.56,2.89 2.00,171.52,2.79 2.00,173.48,2.65 2.00,175.44,2.49 2.00,177.39,2.32 2.00,181.30,1.91 2.00,189.13,1.04 2.00,193.04,0.64 2.00,195.00,0.47 2.00,196.96,0.32 2.00,198.97,0.18"/>
    </edge>
    <edge id="west.393" from="west.393" to="west.442" priority="5" shape="0.00,198.97,0.18 0.00,200.87,0.09 0.00,202.83,0.03 0.00,204.78 0.00,248.06">
        <lane id="west.393_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="2.00,198.97,0.18 2.00,200.87,0.09 2.00,202.83,0.03 2.00,204.78 2.00,248.06"/>
    </edge>
    <edge id="west.442" from="west.442" to="west.491" priority="5" shape="0.00,248.06 0.00,285.00 0.13,286.96 0.51,288.88 1.14,290.74 2.01,292.50 3.10,294.13 4.39,295.61 4.68,295.86">
        <lane id="west.442_0" index="0" allow="passenger" speed="13.89" length="47.11" width="4.00" shape="2.00,248.06 2.00,284.93 2.12,286.70 2.45,288.36 2.99,289.97 3.75,291.50 4.69,292.91 5.79,294.17"/>
    </edge>
    <edge id="west.49" from="west.49" to="west.98" priority="5">
        <lane id="west.49_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="150.90,2.00 101.81,2.00"/>
    </edge>
    <edge id="west.491" from="west.491" to="west.540" priority="5" shape="4.68,295.86 5.87,296.90 7.50,297.99 9.26,298.86 11.12,299.49 13.04,299.87 15.00,300.00 52.71,300.00">
        <lane id="west.491_0" index="0" allow="passenger" speed="13.89" length="44.93" width="4.00" shape="8.15,296.02 8.50,296.25 10.03,297.01 11.64,297.55 13.30,297.88 15.07,298.00 52.71,298.00"/>
    </edge>
    <edge id="west.540" from="west.540" to="west.589" priority="5">
        <lane id="west.540_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="52.71,298.00 101.81,298.00"/>
    </edge>
    <edge id="west.589" from="west.589" to="west.638" priority="5">
        <lane id="west.589_0" index="0" allow="passenger" speed="13.89" length="49.09" width="4.00" shape="101.81,298.00 150.90,298.00"/>
    </edge>
    <edge id="west.638" from="west.638" to="Tt" priority="5">
        <lane id="west.638_0" index="0" allow="passenger" speed="13.89" length="37.10" width="4.00" shape="150.90,298.00 188.00,298.00"/>
    </edge>
    <edge id="west.98" from="west.98" to="west.147" priority="5">
        <lane id="west.98_0" index="0" allow="passenger" speed="13.89" length="49.10" width="4.00" shape="101.81,2.00 52.71,2.00"/>
    </edge>

    <junction id="Tb" type="priority" x="200.00" y="0.00" incLanes="-mid.257_0 -east.638_0 -west.638_0" intLanes=":Tb_0_0 :Tb_1_0 :Tb_2_0 :Tb_3_0 :Tb_4_0 :Tb_6_0" shape="196.00,12.00 204.00,12.00 204.40,8.84 204.89,7.56 205.58,6.47 206.47,5.58 207.56,4.89 208.84,4.40 210.32,4.10 212.00,4.00 212.00,-4.00 188.00,-4.00 188.00,4.00 191.16,4.40 192.44,4.89 193.53,5.58 194.42,6.47 195.11,7.56 195.60,8.84 195.90,10.32" radius="8.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="Tt" type="priority" x="200.00" y="300.00" incLanes="east.638_0 mid.257_0 west.638_0" intLanes=":Tt_0_0 :Tt_6_0 :Tt_2_0 :Tt_3_0 :Tt_4_0 :Tt_5_0" shape="212.00,304.00 212.00,296.00 208.84,295.60 207.56,295.11 206.47,294.42 205.58,293.53 204.89,292.44 204.40,291.16 204.10,289.68 204.00,288.00 196.00,288.00 195.60,291.16 195.11,292.44 194.42,293.53 193.53,294.42 192.44,295.11 191.16,295.60 189.68,295.90 188.00,296.00 188.00,304.00" radius="8.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="east.147" type="priority" x="347.29" y="0.00" incLanes="-east.491_0 east.98_0" intLanes=":east.147_0_0 :east.147_1_0" shape="347.29,4.00 347.29,-4.00 347.29,4.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.196" type="priority" x="395.32" y="4.14" incLanes="-east.442_0 east.147_0" intLanes=":east.196_0_0 :east.196_1_0" shape="392.91,7.34 398.14,1.29 397.53,0.76 397.12,0.38 396.93,0.22 396.72,0.06 396.49,-0.12 396.19,-0.33 395.83,-0.58 390.52,5.50 391.24,5.85 391.51,6.00 391.74,6.15 391.95,6.31 392.15,6.49 392.37,6.72 392.61,7.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.245" type="priority" x="400.00" y="51.94" incLanes="-east.393_0 east.196_0" intLanes=":east.245_0_0 :east.245_1_0" shape="396.00,51.94 404.00,51.94 396.00,51.94" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.295" type="priority" x="400.00" y="101.03" z="0.18" incLanes="-east.344_0 east.245_0" intLanes=":east.295_0_0 :east.295_1_0" shape="396.00,101.03,0.18 404.00,101.03,0.18 396.00,101.03,0.18" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.344" type="priority" x="400.00" y="150.00" z="3.00" incLanes="-east.295_0 east.295_0" intLanes=":east.344_0_0 :east.344_1_0" shape="396.00,150.00,3.00 404.00,150.00,3.00 396.00,150.00,3.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.393" type="priority" x="400.00" y="198.97" z="0.18" incLanes="-east.245_0 east.344_0" intLanes=":east.393_0_0 :east.393_1_0" shape="396.00,198.97,0.18 404.00,198.97,0.18 396.00,198.97,0.18" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.442" type="priority" x="400.00" y="248.06" incLanes="-east.196_0 east.393_0" intLanes=":east.442_0_0 :east.442_1_0" shape="396.00,248.06 404.00,248.06 396.00,248.06" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.49" type="priority" x="249.10" y="0.00" incLanes="-east.589_0 east_0" intLanes=":east.49_0_0 :east.49_1_0" shape="249.10,4.00 249.10,-4.00 249.10,4.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.491" type="priority" x="395.32" y="295.86" incLanes="east.442_0 -east.147_0" intLanes=":east.491_0_0 :east.491_1_0" shape="398.70,298.15 392.71,292.83 392.15,293.43 391.94,293.65 391.73,293.82 391.52,293.97 391.29,294.11 391.02,294.26 390.69,294.42 390.28,294.62 395.60,300.73 396.52,300.13 396.86,299.90 397.15,299.69 397.42,299.48 397.68,299.24 397.97,298.96 398.30,298.60" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.540" type="priority" x="347.29" y="300.00" incLanes="east.491_0 -east.98_0" intLanes=":east.540_0_0 :east.540_1_0" shape="347.29,304.00 347.29,296.00 347.29,304.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.589" type="priority" x="298.19" y="300.00" incLanes="east.540_0 -east.49_0" intLanes=":east.589_0_0 :east.589_1_0" shape="298.19,304.00 298.19,296.00 298.19,304.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.638" type="priority" x="249.10" y="300.00" incLanes="east.589_0 -east_0" intLanes=":east.638_0_0 :east.638_1_0" shape="249.10,304.00 249.10,296.00 249.10,304.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="east.98" type="priority" x="298.19" y="0.00" incLanes="-east.540_0 east.49_0" intLanes=":east.98_0_0 :east.98_1_0" shape="298.19,4.00 298.19,-4.00 298.19,4.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.129" type="priority" x="200.00" y="128.56" z="2.79" incLanes="-mid.129_0 mid.86_0" intLanes=":mid.129_0_0 :mid.129_1_0" shape="196.00,128.56,2.79 204.00,128.56,2.79 196.00,128.56,2.79" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.172" type="priority" x="200.00" y="171.44" z="2.79" incLanes="-mid.86_0 mid.129_0" intLanes=":mid.172_0_0 :mid.172_1_0" shape="196.00,171.44,2.79 204.00,171.44,2.79 196.00,171.44,2.79" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.214" type="priority" x="200.00" y="214.21" incLanes="-mid.43_0 mid.172_0" intLanes=":mid.214_0_0 :mid.214_1_0" shape="196.00,214.21 204.00,214.21 196.00,214.21" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.257" type="priority" x="200.00" y="257.10" incLanes="-mid_0 mid.214_0" intLanes=":mid.257_0_0 :mid.257_1_0" shape="196.00,257.10 204.00,257.10 196.00,257.10" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.43" type="priority" x="200.00" y="42.90" incLanes="-mid.214_0 mid_0" intLanes=":mid.43_0_0 :mid.43_1_0" shape="196.00,42.90 204.00,42.90 196.00,42.90" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.86" type="priority" x="200.00" y="85.79" incLanes="-mid.172_0 mid.43_0" intLanes=":mid.86_0_0 :mid.86_1_0" shape="196.00,85.79 204.00,85.79 196.00,85.79" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.147" type="priority" x="52.71" y="0.00" incLanes="west.98_0 -west.491_0" intLanes=":west.147_0_0 :west.147_1_0" shape="52.71,4.00 52.71,-4.00 52.71,4.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.196" type="priority" x="4.68" y="4.14" incLanes="west.147_0 -west.442_0" intLanes=":west.196_0_0 :west.196_1_0" shape="9.72,5.38 4.40,-0.73 3.48,-0.13 3.14,0.10 2.85,0.31 2.58,0.52 2.32,0.76 2.03,1.04 1.70,1.40 1.30,1.85 7.29,7.17 7.85,6.57 8.06,6.35 8.27,6.18 8.48,6.03 8.71,5.89 8.98,5.74 9.31,5.58" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.245" type="priority" x="0.00" y="51.94" incLanes="-west.393_0 west.196_0" intLanes=":west.245_0_0 :west.245_1_0" shape="-4.00,51.94 4.00,51.94 -4.00,51.94" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.295" type="priority" x="0.00" y="101.03" z="0.18" incLanes="-west.344_0 west.245_0" intLanes=":west.295_0_0 :west.295_1_0" shape="-4.00,101.03,0.18 4.00,101.03,0.18 -4.00,101.03,0.18" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.344" type="priority" x="0.00" y="150.00" z="3.00" incLanes="-west.295_0 west.295_0" intLanes=":west.344_0_0 :west.344_1_0" shape="-4.00,150.00,3.00 4.00,150.00,3.00 -4.00,150.00,3.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.393" type="priority" x="0.00" y="198.97" z="0.18" incLanes="-west.245_0 west.344_0" intLanes=":west.393_0_0 :west.393_1_0" shape="-4.00,198.97,0.18 4.00,198.97,0.18 -4.00,198.97,0.18" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.442" type="priority" x="0.00" y="248.06" incLanes="-west.196_0 west.393_0" intLanes=":west.442_0_0 :west.442_1_0" shape="-4.00,248.06 4.00,248.06 -4.00,248.06" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.49" type="priority" x="150.90" y="0.00" incLanes="west_0 -west.589_0" intLanes=":west.49_0_0 :west.49_1_0" shape="150.90,4.00 150.90,-4.00 150.90,4.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.491" type="priority" x="4.68" y="295.86" incLanes="-west.147_0 west.442_0" intLanes=":west.491_0_0 :west.491_1_0" shape="4.17,300.58 9.48,294.50 8.76,294.15 8.49,294.00 8.26,293.85 8.05,293.69 7.85,293.51 7.63,293.28 7.39,293.00 7.09,292.66 1.86,298.71 2.47,299.24 2.88,299.62 3.07,299.78 3.28,299.94 3.51,300.12 3.81,300.33" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.540" type="priority" x="52.71" y="300.00" incLanes="-west.98_0 west.491_0" intLanes=":west.540_0_0 :west.540_1_0" shape="52.71,304.00 52.71,296.00 52.71,304.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.589" type="priority" x="101.81" y="300.00" incLanes="-west.49_0 west.540_0" intLanes=":west.589_0_0 :west.589_1_0" shape="101.81,304.00 101.81,296.00 101.81,304.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.638" type="priority" x="150.90" y="300.00" incLanes="-west_0 west.589_0" intLanes=":west.638_0_0 :west.638_1_0" shape="150.90,304.00 150.90,296.00 150.90,304.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="west.98" type="priority" x="101.81" y="0.00" incLanes="west.49_0 -west.540_0" intLanes=":west.98_0_0 :west.98_1_0" shape="101.81,4.00 101.81,-4.00 101.81,4.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":Tb_6_0" type="internal" x="194.40" y="-0.96" incLanes=":Tb_5_0 -east.638_0" intLanes=":Tb_1_0 :Tb_2_0 :Tb_3_0"/>
    <junction id=":Tt_6_0" type="internal" x="205.60" y="300.96" incLanes=":Tt_1_0 west.638_0" intLanes=":Tt_3_0 :Tt_4_0 :Tt_5_0"/>

    <connection from="-east" to="-east.49" fromLane="0" toLane="0" via=":east.638_1_0" dir="s" state="M"/>
    <connection from="-east.147" to="-east.196" fromLane="0" toLane="0" via=":east.491_1_0" dir="s" state="M"/>
    <connection from="-east.196" to="-east.245" fromLane="0" toLane="0" via=":east.442_0_0" dir="s" state="M"/>
    <connection from="-east.245" to="-east.295" fromLane="0" toLane="0" via=":east.393_0_0" dir="s" state="M"/>
    <connection from="-east.295" to="-east.344" fromLane="0" toLane="0" via=":east.344_0_0" dir="s" state="M"/>
    <connection from="-east.344" to="-east.393" fromLane="0" toLane="0" via=":east.295_0_0" dir="s" state="M"/>
    <connection from="-east.393" to="-east.442" fromLane="0" toLane="0" via=":east.245_0_0" dir="s" state="M"/>
    <connection from="-east.442" to="-east.491" fromLane="0" toLane="0" via=":east.196_0_0" dir="s" state="M"/>
    <connection from="-east.49" to="-east.98" fromLane="0" toLane="0" via=":east.589_1_0" dir="s" state="M"/>
    <connection from="-east.491" to="-east.540" fromLane="0" toLane="0" via=":east.147_0_0" dir="s" state="M"/>
    <connection from="-east.540" to="-east.589" fromLane="0" toLane="0" via=":east.98_0_0" dir="s" state="M"/>
    <connection from="-east.589" to="-east.638" fromLane="0" toLane="0" via=":east.49_0_0" dir="s" state="M"/>
    <connection from="-east.638" to="mid" fromLane="0" toLane="0" via=":Tb_2_0" dir="r" state="M"/>
    <connection from="-east.638" to="west" fromLane="0" toLane="0" via=":Tb_3_0" dir="s" state="M"/>
    <connection from="-east.98" to="-east.147" fromLane="0" toLane="0" via=":east.540_1_0" dir="s" state="M"/>
    <connection from="-mid" to="-mid.43" fromLane="0" toLane="0" via=":mid.257_0_0" dir="s" state="M"/>
    <connection from="-mid.129" to="-mid.172" fromLane="0" toLane="0" via=":mid.129_0_0" dir="s" state="M"/>
    <connection from="-mid.172" to="-mid.214" fromLane="0" toLane="0" via=":mid.86_0_0" dir="s" state="M"/>
    <connection from="-mid.214" to="-mid.257" fromLane="0" toLane="0" via=":mid.43_0_0" dir="s" state="M"/>
    <connection from="-mid.257" to="west" fromLane="0" toLane="0" via=":Tb_0_0" dir="r" state="m"/>
    <connection from="-mid.257" to="east" fromLane="0" toLane="0" via=":Tb_1_0" dir="l" state="m"/>
    <connection from="-mid.43" to="-mid.86" fromLane="0" toLane="0" via=":mid.214_0_0" dir="s" state="M"/>
    <connection from="-mid.86" to="-mid.129" fromLane="0" toLane="0" via=":mid.172_0_0" dir="s" state="M"/>
    <connection from="-west" to="-west.49" fromLane="0" toLane="0" via=":west.638_0_0" dir="s" state="M"/>
    <connection from="-west.147" to="-west.196" fromLane="0" toLane="0" via=":west.491_0_0" dir="s" state="M"/>
    <connection from="-west.196" to="-west.245" fromLane="0" toLane="0" via=":west.442_0_0" dir="s" state="M"/>
    <connection from="-west.245" to="-west.295" fromLane="0" toLane="0" via=":west.393_0_0" dir="s" state="M"/>
    <connection from="-west.295" to="-west.344" fromLane="0" toLane="0" via=":west.344_0_0" dir="s" state="M"/>
    <connection from="-west.344" to="-west.393" fromLane="0" toLane="0" via=":west.295_0_0" dir="s" state="M"/>
    <connection from="-west.393" to="-west.442" fromLane="0" toLane="0" via=":west.245_0_0" dir="s" state="M"/>
    <connection from="-west.442" to="-west.491" fromLane="0" toLane="0" via=":west.196_1_0" dir="s" state="M"/>
    <connection from="-west.49" to="-west.98" fromLane="0" toLane="0" via=":west.589_0_0" dir="s" state="M"/>
    <connection from="-west.491" to="-west.540" fromLane="0" toLane="0" via=":west.147_1_0" dir="s" state="M"/>
    <connection from="-west.540" to="-west.589" fromLane="0" toLane="0" via=":west.98_1_0" dir="s" state="M"/>
    <connection from="-west.589" to="-west.638" fromLane="0" toLane="0" via=":west.49_1_0" dir="s" state="M"/>
    <connection from="-west.638" to="east" fromLane="0" toLane="0" via=":Tb_4_0" dir="s" state="M"/>
    <connection from="-west.638" to="mid" fromLane="0" toLane="0" via=":Tb_5_0" dir="l" state="m"/>
    <connection from="-west.98" to="-west.147" fromLane="0" toLane="0" via=":west.540_0_0" dir="s" state="M"/>
    <connection from="east" to="east.49" fromLane="0" toLane="0" via=":east.49_1_0" dir="s" state="M"/>
    <connection from="east.147" to="east.196" fromLane="0" toLane="0" via=":east.196_1_0" dir="s" state="M"/>
    <connection from="east.196" to="east.245" fromLane="0" toLane="0" via=":east.245_1_0" dir="s" state="M"/>
    <connection from="east.245" to="east.295" fromLane="0" toLane="0" via=":east.295_1_0" dir="s" state="M"/>
    <connection from="east.295" to="east.344" fromLane="0" toLane="0" via=":east.344_1_0" dir="s" state="M"/>
    <connection from="east.344" to="east.393" fromLane="0" toLane="0" via=":east.393_1_0" dir="s" state="M"/>
    <connection from="east.393" to="east.442" fromLane="0" toLane="0" via=":east.442_1_0" dir="s" state="M"/>
    <connection from="east.442" to="east.491" fromLane="0" toLane="0" via=":east.491_0_0" dir="s" state="M"/>
    <connection from="east.49" to="east.98" fromLane="0" toLane="0" via=":east.98_1_0" dir="s" state="M"/>
    <connection from="east.491" to="east.540" fromLane="0" toLane="0" via=":east.540_0_0" dir="s" state="M"/>
    <connection from="east.540" to="east.589" fromLane="0" toLane="0" via=":east.589_0_0" dir="s" state="M"/>
    <connection from="east.589" to="east.638" fromLane="0" toLane="0" via=":east.638_0_0" dir="s" state="M"/>
    <connection from="east.638" to="-west" fromLane="0" toLane="0" via=":Tt_0_0" dir="s" state="M"/>
    <connection from="east.638" to="-mid" fromLane="0" toLane="0" via=":Tt_1_0" dir="l" state="m"/>
    <connection from="east.98" to="east.147" fromLane="0" toLane="0" via=":east.147_1_0" dir="s" state="M"/>
    <connection from="mid" to="mid.43" fromLane="0" toLane="0" via=":mid.43_1_0" dir="s" state="M"/>
    <connection from="mid.129" to="mid.172" fromLane="0" toLane="0" via=":mid.172_1_0" dir="s" state="M"/>
    <connection from="mid.172" to="mid.214" fromLane="0" toLane="0" via=":mid.214_1_0" dir="s" state="M"/>
    <connection from="mid.214" to="mid.257" fromLane="0" toLane="0" via=":mid.257_1_0" dir="s" state="M"/>
    <connection from="mid.257" to="-east" fromLane="0" toLane="0" via=":Tt_2_0" dir="r" state="m"/>
    <connection from="mid.257" to="-west" fromLane="0" toLane="0" via=":Tt_3_0" dir="l" state="m"/>
    <connection from="mid.43" to="mid.86" fromLane="0" toLane="0" via=":mid.86_1_0" dir="s" state="M"/>
    <connection from="mid.86" to="mid.129" fromLane="0" toLane="0" via=":mid.129_1_0" dir="s" state="M"/>
    <connection from="west" to="west.49" fromLane="0" toLane="0" via=":west.49_0_0" dir="s" state="M"/>
    <connection from="west.147" to="west.196" fromLane="0" toLane="0" via=":west.196_0_0" dir="s" state="M"/>
    <connection from="west.196" to="west.245" fromLane="0" toLane="0" via=":west.245_1_0" dir="s" state="M"/>
    <connection from="west.245" to="west.295" fromLane="0" toLane="0" via=":west.295_1_0" dir="s" state="M"/>
    <connection from="west.295" to="west.344" fromLane="0" toLane="0" via=":west.344_1_0" dir="s" state="M"/>
    <connection from="west.344" to="west.393" fromLane="0" toLane="0" via=":west.393_1_0" dir="s" state="M"/>
    <connection from="west.393" to="west.442" fromLane="0" toLane="0" via=":west.442_1_0" dir="s" state="M"/>
    <connection from="west.442" to="west.491" fromLane="0" toLane="0" via=":west.491_1_0" dir="s" state="M"/>
    <connection from="west.49" to="west.98" fromLane="0" toLane="0" via=":west.98_0_0" dir="s" state="M"/>
    <connection from="west.491" to="west.540" fromLane="0" toLane="0" via=":west.540_1_0" dir="s" state="M"/>
    <connection from="west.540" to="west.589" fromLane="0" toLane="0" via=":west.589_1_0" dir="s" state="M"/>
    <connection from="west.589" to="west.638" fromLane="0" toLane="0" via=":west.638_1_0" dir="s" state="M"/>
    <connection from="west.638" to="-mid" fromLane="0" toLane="0" via=":Tt_4_0" dir="r" state="M"/>
    <connection from="west.638" to="-east" fromLane="0" toLane="0" via=":Tt_5_0" dir="s" state="M"/>
    <connection from="west.98" to="west.147" fromLane="0" toLane="0" via=":west.147_0_0" dir="s" state="M"/>

    <connection from=":Tb_0" to="west" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Tb_1" to="east" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Tb_2" to="mid" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Tb_3" to="west" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Tb_4" to="east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Tb_5" to="mid" fromLane="0" toLane="0" via=":Tb_6_0" dir="l" state="m"/>
    <connection from=":Tb_6" to="mid" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Tt_0" to="-west" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Tt_1" to="-mid" fromLane="0" toLane="0" via=":Tt_6_0" dir="l" state="m"/>
    <connection from=":Tt_6" to="-mid" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Tt_2" to="-east" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Tt_3" to="-west" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Tt_4" to="-mid" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Tt_5" to="-east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.147_0" to="-east.540" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.147_1" to="east.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.196_0" to="-east.491" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.196_1" to="east.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.245_0" to="-east.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.245_1" to="east.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.295_0" to="-east.393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.295_1" to="east.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.344_0" to="-east.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.344_1" to="east.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.393_0" to="-east.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.393_1" to="east.393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.442_0" to="-east.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.442_1" to="east.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.49_0" to="-east.638" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.49_1" to="east.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.491_0" to="east.491" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.491_1" to="-east.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.540_0" to="east.540" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.540_1" to="-east.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.589_0" to="east.589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.589_1" to="-east.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.638_0" to="east.638" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.638_1" to="-east.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.98_0" to="-east.589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":east.98_1" to="east.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.129_0" to="-mid.172" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.129_1" to="mid.129" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.172_0" to="-mid.129" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.172_1" to="mid.172" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.214_0" to="-mid.86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.214_1" to="mid.214" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.257_0" to="-mid.43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.257_1" to="mid.257" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.43_0" to="-mid.257" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.43_1" to="mid.43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.86_0" to="-mid.214" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.86_1" to="mid.86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.147_0" to="west.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.147_1" to="-west.540" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.196_0" to="west.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.196_1" to="-west.491" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.245_0" to="-west.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.245_1" to="west.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.295_0" to="-west.393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.295_1" to="west.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.344_0" to="-west.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.344_1" to="west.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.393_0" to="-west.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.393_1" to="west.393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.442_0" to="-west.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.442_1" to="west.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.49_0" to="west.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.49_1" to="-west.638" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.491_0" to="-west.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.491_1" to="west.491" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.540_0" to="-west.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.540_1" to="west.540" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.589_0" to="-west.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.589_1" to="west.589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.638_0" to="-west.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.638_1" to="west.638" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.98_0" to="west.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":west.98_1" to="-west.589" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
