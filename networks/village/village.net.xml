<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T15:29:38.518270+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="village.nod.xml"/>
        <edge-files value="village.edg.xml"/>
    </input>

    <output>
        <write-license value="false"/>
        <output-file value="village.net.xml.yye0c2dd.tmp"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,260.00,180.00" origBoundary="0.00,-0.00,260.00,180.00" projParameter="!"/>

    <edge id=":Te_0" function="internal">
        <lane id=":Te_0_0" index="0" allow="passenger" speed="13.89" length="23.25" width="3.50" shape="261.75,68.94 261.35,92.19"/>
    </edge>
    <edge id=":Te_1" function="internal">
        <lane id=":Te_1_0" index="0" allow="passenger" speed="10.37" length="5.69" width="3.50" shape="261.75,68.94 260.90,74.56"/>
    </edge>
    <edge id=":Te_6" function="internal">
        <lane id=":Te_6_0" index="0" allow="passenger" speed="10.37" length="16.26" width="3.50" shape="260.90,74.56 258.36,78.84 254.13,81.77 248.20,83.35"/>
    </edge>
    <edge id=":Te_2" function="internal">
        <lane id=":Te_2_0" index="0" allow="passenger" speed="9.14" length="16.83" width="3.50" shape="247.74,79.89 252.34,78.67 255.62,76.44 257.59,73.20 258.25,68.94"/>
    </edge>
    <edge id=":Te_3" function="internal">
        <lane id=":Te_3_0" index="0" allow="passenger" speed="9.28" length="21.83" width="3.50" shape="247.74,79.89 253.87,79.94 258.18,82.01 260.68,86.09 261.35,92.19"/>
    </edge>
    <edge id=":Te_4" function="internal">
        <lane id=":Te_4_0" index="0" allow="passenger" speed="7.90" length="15.47" width="3.50" shape="257.85,92.07 257.37,87.76 255.61,84.86 252.55,83.40 248.20,83.35"/>
    </edge>
    <edge id=":Te_5" function="internal">
        <lane id=":Te_5_0" index="0" allow="passenger" speed="13.89" length="23.14" width="3.50" shape="257.85,92.07 258.25,68.94"/>
    </edge>
    <edge id=":Tw_0" function="internal">
        <lane id=":Tw_0_0" index="0" allow="passenger" speed="13.89" length="23.01" width="3.50" shape="-1.75,101.71 -1.75,78.69"/>
    </edge>
    <edge id=":Tw_1" function="internal">
        <lane id=":Tw_1_0" index="0" allow="passenger" speed="9.56" length="5.83" width="3.50" shape="-1.75,101.71 -0.92,95.93"/>
    </edge>
    <edge id=":Tw_6" function="internal">
        <lane id=":Tw_6_0" index="0" allow="passenger" speed="9.56" length="15.69" width="3.50" shape="-0.92,95.93 -0.90,95.82 1.63,91.73 5.86,89.43 11.79,88.92"/>
    </edge>
    <edge id=":Tw_2" function="internal">
        <lane id=":Tw_2_0" index="0" allow="passenger" speed="8.23" length="15.64" width="3.50" shape="11.59,92.42 7.28,92.79 4.21,94.46 2.36,97.43 1.75,101.71"/>
    </edge>
    <edge id=":Tw_3" function="internal">
        <lane id=":Tw_3_0" index="0" allow="passenger" speed="9.98" length="21.55" width="3.50" shape="11.59,92.42 5.75,91.27 1.58,88.60 -0.92,84.41 -1.75,78.69"/>
    </edge>
    <edge id=":Tw_4" function="internal">
        <lane id=":Tw_4_0" index="0" allow="passenger" speed="8.70" length="16.14" width="3.50" shape="1.75,78.69 2.38,82.95 4.26,86.08 7.40,88.07 11.79,88.92"/>
    </edge>
    <edge id=":Tw_5" function="internal">
        <lane id=":Tw_5_0" index="0" allow="passenger" speed="13.89" length="23.01" width="3.50" shape="1.75,78.69 1.75,101.71"/>
    </edge>
    <edge id=":mid.130_0" function="internal">
        <lane id=":mid.130_0_0" index="0" allow="passenger" speed="13.89" length="0.31" width="3.50" shape="130.53,94.73 130.22,94.74"/>
    </edge>
    <edge id=":mid.130_1" function="internal">
        <lane id=":mid.130_1_0" index="0" allow="passenger" speed="13.89" length="0.29" width="3.50" shape="130.10,91.25 130.38,91.24"/>
    </edge>
    <edge id=":mid.174_0" function="internal">
        <lane id=":mid.174_0_0" index="0" allow="passenger" speed="13.89" length="0.31" width="3.50" shape="173.99,91.96 173.68,91.99"/>
    </edge>
    <edge id=":mid.174_1" function="internal">
        <lane id=":mid.174_1_0" index="0" allow="passenger" speed="13.89" length="0.29" width="3.50" shape="173.38,88.50 173.67,88.47"/>
    </edge>
    <edge id=":mid.217_0" function="internal">
        <lane id=":mid.217_0_0" index="0" allow="passenger" speed="13.89" length="0.31" width="3.50" shape="217.26,87.36 216.96,87.40"/>
    </edge>
    <edge id=":mid.217_1" function="internal">
        <lane id=":mid.217_1_0" index="0" allow="passenger" speed="13.89" length="0.29" width="3.50" shape="216.54,83.92 216.83,83.88"/>
    </edge>
    <edge id=":mid.43_0" function="internal">
        <lane id=":mid.43_0_0" index="0" allow="passenger" speed="13.89" length="0.31" width="3.50" shape="43.48,94.09 43.17,94.08"/>
    </edge>
    <edge id=":mid.43_1" function="internal">
        <lane id=":mid.43_1_0" index="0" allow="passenger" speed="13.89" length="0.29" width="3.50" shape="43.33,90.58 43.62,90.60"/>
    </edge>
    <edge id=":mid.87_0" function="internal">
        <lane id=":mid.87_0_0" index="0" allow="passenger" speed="13.89" length="0.31" width="3.50" shape="86.99,95.34 86.68,95.34"/>
    </edge>
    <edge id=":mid.87_1" function="internal">
        <lane id=":mid.87_1_0" index="0" allow="passenger" speed="13.89" length="0.29" width="3.50" shape="86.72,91.84 87.01,91.84"/>
    </edge>
    <edge id=":north.135_0" function="internal">
        <lane id=":north.135_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="49.91,176.08 49.91,176.08"/>
    </edge>
    <edge id=":north.135_1" function="internal">
        <lane id=":north.135_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="49.37,172.62 49.37,172.62"/>
    </edge>
    <edge id=":north.180_0" function="internal">
        <lane id=":north.180_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="94.36,169.24 94.36,169.24"/>
    </edge>
    <edge id=":north.180_1" function="internal">
        <lane id=":north.180_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="93.82,165.78 93.82,165.78"/>
    </edge>
    <edge id=":north.225_0" function="internal">
        <lane id=":north.225_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="138.80,162.40 138.80,162.40"/>
    </edge>
    <edge id=":north.225_1" function="internal">
        <lane id=":north.225_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="138.26,158.94 138.26,158.94"/>
    </edge>
    <edge id=":north.270_0" function="internal">
        <lane id=":north.270_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="183.25,155.57 183.25,155.57"/>
    </edge>
    <edge id=":north.270_1" function="internal">
        <lane id=":north.270_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="182.71,152.11 182.71,152.11"/>
    </edge>
    <edge id=":north.315_0" function="internal">
        <lane id=":north.315_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="227.69,148.73 227.69,148.73"/>
    </edge>
    <edge id=":north.315_1" function="internal">
        <lane id=":north.315_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="227.15,145.27 227.15,145.27"/>
    </edge>
    <edge id=":north.360_0" function="internal">
        <lane id=":north.360_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="260.28,125.00 260.28,125.00"/>
    </edge>
    <edge id=":north.360_1" function="internal">
        <lane id=":north.360_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="256.78,124.88 256.78,124.88"/>
    </edge>
    <edge id=":north.45_0" function="internal">
        <lane id=":north.45_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="-1.75,134.97 -1.75,134.97"/>
    </edge>
    <edge id=":north.45_1" function="internal">
        <lane id=":north.45_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="1.75,134.97 1.75,134.97"/>
    </edge>
    <edge id=":north.90_0" function="internal">
        <lane id=":north.90_0_0" index="0" allow="passenger" speed="13.89" length="0.29" width="3.50" shape="4.69,179.61 4.45,179.45"/>
    </edge>
    <edge id=":north.90_1" function="internal">
        <lane id=":north.90_1_0" index="0" allow="passenger" speed="13.89" length="0.31" width="3.50" shape="6.28,176.47 6.54,176.63"/>
    </edge>
    <edge id=":south.140_0" function="internal">
        <lane id=":south.140_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="55.06,1.75 55.06,1.75"/>
    </edge>
    <edge id=":south.140_1" function="internal">
        <lane id=":south.140_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="55.06,-1.75 55.06,-1.75"/>
    </edge>
    <edge id=":south.187_0" function="internal">
        <lane id=":south.187_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="101.69,1.75 101.69,1.75"/>
    </edge>
    <edge id=":south.187_1" function="internal">
        <lane id=":south.187_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="101.69,-1.75 101.69,-1.75"/>
    </edge>
    <edge id=":south.233_0" function="internal">
        <lane id=":south.233_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="148.31,1.75 148.31,1.75"/>
    </edge>
    <edge id=":south.233_1" function="internal">
        <lane id=":south.233_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="148.31,-1.75 148.31,-1.75"/>
    </edge>
    <edge id=":south.280_0" function="internal">
        <lane id=":south.280_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="194.94,1.75 194.94,1.75"/>
    </edge>
    <edge id=":south.280_1" function="internal">
        <lane id=":south.280_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="194.94,-1.75 194.94,-1.75"/>
    </edge>
    <edge id=":south.326_0" function="internal">
        <lane id=":south.326_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="241.57,1.75 241.57,1.75"/>
    </edge>
    <edge id=":south.326_1" function="internal">
        <lane id=":south.326_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="241.57,-1.75 241.57,-1.75"/>
    </edge>
    <edge id=":south.373_0" function="internal">
        <lane id=":south.373_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="258.25,33.37 258.25,33.37"/>
    </edge>
    <edge id=":south.373_1" function="internal">
        <lane id=":south.373_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="261.75,33.37 261.75,33.37"/>
    </edge>
    <edge id=":south.47_0" function="internal">
        <lane id=":south.47_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="-1.75,43.37 -1.75,43.37"/>
    </edge>
    <edge id=":south.47_1" function="internal">
        <lane id=":south.47_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="1.75,43.37 1.75,43.37"/>
    </edge>
    <edge id=":south.93_0" function="internal">
        <lane id=":south.93_0_0" index="0" allow="passenger" speed="13.89" length="0.27" width="3.50" shape="9.05,2.20 8.97,2.22 8.92,2.23 8.87,2.25 8.79,2.28"/>
    </edge>
    <edge id=":south.93_1" function="internal">
        <lane id=":south.93_1_0" index="0" allow="passenger" speed="13.89" length="0.80" width="3.50" shape="7.48,-0.97 7.70,-1.06 7.85,-1.11 8.01,-1.15 8.24,-1.20"/>
    </edge>

    <edge id="-mid" from="Te" to="mid.217" priority="5" shape="260.00,80.00 245.00,82.02 235.00,83.34 225.00,84.63 216.90,85.64">
        <lane id="-mid_0" index="0" allow="passenger" speed="13.89" length="31.20" width="3.50" shape="248.20,83.35 245.23,83.75 235.23,85.08 225.22,86.37 217.26,87.36"/>
    </edge>
    <edge id="-mid.130" from="mid.130" to="mid.87" priority="5" shape="130.31,92.99 125.00,93.18 120.00,93.33 115.00,93.45 110.00,93.54 105.00,93.60 100.00,93.63 95.00,93.64 86.85,93.59">
        <lane id="-mid.130_0" index="0" allow="passenger" speed="13.89" length="43.24" width="3.50" shape="130.22,94.74 125.06,94.93 120.05,95.08 115.04,95.20 110.03,95.29 105.02,95.35 100.01,95.38 94.99,95.39 86.99,95.34"/>
    </edge>
    <edge id="-mid.174" from="mid.87" to="mid.43" priority="5" shape="86.85,93.59 80.00,93.51 75.00,93.41 70.00,93.30 65.00,93.16 55.00,92.82 50.00,92.62 43.40,92.34">
        <lane id="-mid.174_0" index="0" allow="passenger" speed="13.89" length="43.23" width="3.50" shape="86.68,95.34 79.97,95.26 74.96,95.16 69.96,95.05 64.94,94.91 54.94,94.57 49.93,94.37 43.48,94.09"/>
    </edge>
    <edge id="-mid.217" from="mid.43" to="Tw" priority="5" shape="43.40,92.34 35.00,91.94 25.00,91.42 15.00,90.86 0.00,90.00">
        <lane id="-mid.217_0" index="0" allow="passenger" speed="13.89" length="31.62" width="3.50" shape="43.17,94.08 34.91,93.69 24.91,93.17 14.90,92.61 11.59,92.42"/>
    </edge>
    <edge id="-mid.43" from="mid.217" to="mid.174" priority="5" shape="216.90,85.64 210.00,86.47 205.00,87.05 195.00,88.16 190.00,88.68 185.00,89.18 180.00,89.66 173.68,90.23">
        <lane id="-mid.43_0" index="0" allow="passenger" speed="13.89" length="43.22" width="3.50" shape="216.96,87.40 210.21,88.21 205.20,88.79 195.19,89.90 190.18,90.42 185.17,90.92 180.16,91.40 173.99,91.96"/>
    </edge>
    <edge id="-mid.87" from="mid.174" to="mid.130" priority="5" shape="173.68,90.23 170.00,90.54 165.00,90.95 160.00,91.33 155.00,91.68 150.00,92.00 145.00,92.29 140.00,92.56 135.00,92.79 130.31,92.99">
        <lane id="-mid.87_0" index="0" allow="passenger" speed="13.89" length="43.24" width="3.50" shape="173.68,91.99 170.14,92.28 165.14,92.69 160.13,93.08 155.12,93.43 150.11,93.75 145.10,94.04 140.09,94.31 135.08,94.54 130.53,94.73"/>
    </edge>
    <edge id="-north" from="Te" to="north.360" priority="5">
        <lane id="-north_0" index="0" allow="passenger" speed="13.89" length="32.83" width="3.50" shape="261.35,92.19 260.28,125.00"/>
    </edge>
    <edge id="-north.135" from="north.270" to="north.225" priority="5">
        <lane id="-north.135_0" index="0" allow="passenger" speed="13.89" length="44.97" width="3.50" shape="183.25,155.57 138.80,162.40"/>
    </edge>
    <edge id="-north.180" from="north.225" to="north.180" priority="5">
        <lane id="-north.180_0" index="0" allow="passenger" speed="13.89" length="44.96" width="3.50" shape="138.80,162.40 94.36,169.24"/>
    </edge>
    <edge id="-north.225" from="north.180" to="north.135" priority="5">
        <lane id="-north.225_0" index="0" allow="passenger" speed="13.89" length="44.97" width="3.50" shape="94.36,169.24 49.91,176.08"/>
    </edge>
    <edge id="-north.270" from="north.135" to="north.90" priority="5" shape="49.64,174.35 13.82,179.86 11.95,180.00 10.08,179.84 8.25,179.40 6.52,178.68 5.49,178.04">
        <lane id="-north.270_0" index="0" allow="passenger" speed="13.89" length="46.06" width="3.50" shape="49.91,176.08 14.02,181.60 11.94,181.76 9.80,181.57 7.71,181.07 5.72,180.24 4.69,179.61"/>
    </edge>
    <edge id="-north.315" from="north.90" to="north.45" priority="5" shape="5.49,178.04 4.92,177.69 3.50,176.47 2.28,175.04 1.30,173.44 0.58,171.70 0.15,169.87 0.00,168.00 0.00,134.97">
        <lane id="-north.315_0" index="0" allow="passenger" speed="13.89" length="46.61" width="3.50" shape="4.45,179.45 3.89,179.11 2.26,177.71 0.86,176.07 -0.26,174.24 -1.09,172.24 -1.58,170.14 -1.75,168.07 -1.75,134.97"/>
    </edge>
    <edge id="-north.360" from="north.45" to="Tw" priority="5">
        <lane id="-north.360_0" index="0" allow="passenger" speed="13.89" length="33.26" width="3.50" shape="-1.75,134.97 -1.75,101.71"/>
    </edge>
    <edge id="-north.45" from="north.360" to="north.315" priority="5" shape="258.53,124.94 258.30,131.95 258.15,133.84 257.71,135.67 256.99,137.42 256.00,139.03 254.77,140.46 253.33,141.68 251.71,142.66 249.97,143.38 248.13,143.81 227.42,147.00">
        <lane id="-north.45_0" index="0" allow="passenger" speed="13.89" length="47.40" width="3.50" shape="260.28,125.00 260.05,132.02 259.88,134.12 259.38,136.21 258.55,138.22 257.42,140.07 256.01,141.71 254.35,143.11 252.50,144.23 250.51,145.05 248.46,145.53 227.69,148.73"/>
    </edge>
    <edge id="-north.90" from="north.315" to="north.270" priority="5">
        <lane id="-north.90_0" index="0" allow="passenger" speed="13.89" length="44.96" width="3.50" shape="227.69,148.73 183.25,155.57"/>
    </edge>
    <edge id="-south" from="Te" to="south.373" priority="5">
        <lane id="-south_0" index="0" allow="passenger" speed="13.89" length="35.57" width="3.50" shape="258.25,68.94 258.25,33.37"/>
    </edge>
    <edge id="-south.140" from="south.280" to="south.233" priority="5">
        <lane id="-south.140_0" index="0" allow="passenger" speed="13.89" length="46.63" width="3.50" shape="194.94,1.75 148.31,1.75"/>
    </edge>
    <edge id="-south.187" from="south.233" to="south.187" priority="5">
        <lane id="-south.187_0" index="0" allow="passenger" speed="13.89" length="46.62" width="3.50" shape="148.31,1.75 101.69,1.75"/>
    </edge>
    <edge id="-south.233" from="south.187" to="south.140" priority="5">
        <lane id="-south.233_0" index="0" allow="passenger" speed="13.89" length="46.63" width="3.50" shape="101.69,1.75 55.06,1.75"/>
    </edge>
    <edge id="-south.280" from="south.140" to="south.93" priority="5" shape="55.06,0.00 12.00,0.00 10.12,0.15 8.48,0.54">
        <lane id="-south.280_0" index="0" allow="passenger" speed="13.89" length="46.05" width="3.50" shape="55.06,1.75 12.07,1.75 10.39,1.88 9.05,2.20"/>
    </edge>
    <edge id="-south.326" from="south.93" to="south.47" priority="5" shape="8.48,0.54 8.29,0.59 6.55,1.31 4.95,2.29 3.51,3.51 2.29,4.95 1.31,6.55 0.59,8.29 0.15,10.12 0.00,12.00 0.00,43.37">
        <lane id="-south.326_0" index="0" allow="passenger" speed="13.89" length="44.19" width="3.50" shape="8.79,2.28 7.35,2.87 5.98,3.71 4.75,4.75 3.71,5.98 2.87,7.35 2.26,8.83 1.88,10.40 1.75,12.07 1.75,43.37"/>
    </edge>
    <edge id="-south.373" from="south.47" to="Tw" priority="5">
        <lane id="-south.373_0" index="0" allow="passenger" speed="13.89" length="35.32" width="3.50" shape="1.75,43.37 1.75,78.69"/>
    </edge>
    <edge id="-south.47" from="south.373" to="south.326" priority="5" shape="260.00,33.37 260.00,12.00 259.85,10.12 259.41,8.29 258.69,6.55 257.71,4.95 256.48,3.51 255.05,2.29 253.45,1.31 251.71,0.59 249.88,0.15 248.00,0.00 241.57,0.00">
        <lane id="-south.47_0" index="0" allow="passenger" speed="13.89" length="43.87" width="3.50" shape="258.25,33.37 258.25,12.07 258.12,10.40 257.74,8.83 257.13,7.35 256.29,5.98 255.24,4.75 254.02,3.71 252.65,2.87 251.17,2.26 249.60,1.88 247.93,1.75 241.57,1.75"/>
    </edge>
    <edge id="-south.93" from="south.326" to="south.280" priority="5">
        <lane id="-south.93_0" index="0" allow="passenger" speed="13.89" length="46.63" width="3.50" shape="241.57,1.75 194.94,1.75"/>
    </edge>
    <edge id="mid" from="Tw" to="mid.43" priority="5" shape="0.00,90.00 15.00,90.86 25.00,91.42 35.00,91.94 43.40,92.34">
        <lane id="mid_0" index="0" allow="passenger" speed="13.89" length="31.59" width="3.50" shape="11.79,88.92 15.10,89.11 25.09,89.67 35.09,90.19 43.33,90.58"/>
    </edge>
    <edge id="mid.130" from="mid.130" to="mid.174" priority="5" shape="130.31,92.99 135.00,92.79 140.00,92.56 145.00,92.29 150.00,92.00 155.00,91.68 160.00,91.33 165.00,90.95 170.00,90.54 173.68,90.23">
        <lane id="mid.130_0" index="0" allow="passenger" speed="13.89" length="43.09" width="3.50" shape="130.38,91.24 134.92,91.04 139.91,90.81 144.90,90.54 149.89,90.25 154.88,89.93 159.87,89.58 164.86,89.21 169.86,88.80 173.38,88.50"/>
    </edge>
    <edge id="mid.174" from="mid.174" to="mid.217" priority="5" shape="173.68,90.23 180.00,89.66 185.00,89.18 190.00,88.68 195.00,88.16 205.00,87.05 210.00,86.47 216.90,85.64">
        <lane id="mid.174_0" index="0" allow="passenger" speed="13.89" length="43.11" width="3.50" shape="173.67,88.47 179.84,87.92 184.83,87.44 189.82,86.94 194.81,86.42 204.80,85.31 209.79,84.73 216.54,83.92"/>
    </edge>
    <edge id="mid.217" from="mid.217" to="Te" priority="5" shape="216.90,85.64 225.00,84.63 235.00,83.34 245.00,82.02 260.00,80.00">
        <lane id="mid.217_0" index="0" allow="passenger" speed="13.89" length="31.16" width="3.50" shape="216.83,83.88 224.78,82.89 234.77,81.60 244.77,80.29 247.74,79.89"/>
    </edge>
    <edge id="mid.43" from="mid.43" to="mid.87" priority="5" shape="43.40,92.34 50.00,92.62 55.00,92.82 65.00,93.16 70.00,93.30 75.00,93.41 80.00,93.51 86.85,93.59">
        <lane id="mid.43_0" index="0" allow="passenger" speed="13.89" length="43.12" width="3.50" shape="43.62,90.60 50.07,90.87 55.06,91.07 65.06,91.41 70.04,91.55 75.04,91.66 80.03,91.76 86.72,91.84"/>
    </edge>
    <edge id="mid.87" from="mid.87" to="mid.130" priority="5" shape="86.85,93.59 95.00,93.64 100.00,93.63 105.00,93.60 110.00,93.54 115.00,93.45 120.00,93.33 125.00,93.18 130.31,92.99">
        <lane id="mid.87_0" index="0" allow="passenger" speed="13.89" length="43.10" width="3.50" shape="87.01,91.84 95.01,91.89 99.99,91.88 104.98,91.85 109.97,91.79 114.96,91.70 119.95,91.58 124.94,91.43 130.10,91.25"/>
    </edge>
    <edge id="north" from="Tw" to="north.45" priority="5">
        <lane id="north_0" index="0" allow="passenger" speed="13.89" length="33.26" width="3.50" shape="1.75,101.71 1.75,134.97"/>
    </edge>
    <edge id="north.135" from="north.135" to="north.180" priority="5">
        <lane id="north.135_0" index="0" allow="passenger" speed="13.89" length="44.97" width="3.50" shape="49.37,172.62 93.82,165.78"/>
    </edge>
    <edge id="north.180" from="north.180" to="north.225" priority="5">
        <lane id="north.180_0" index="0" allow="passenger" speed="13.89" length="44.96" width="3.50" shape="93.82,165.78 138.26,158.94"/>
    </edge>
    <edge id="north.225" from="north.225" to="north.270" priority="5">
        <lane id="north.225_0" index="0" allow="passenger" speed="13.89" length="44.97" width="3.50" shape="138.26,158.94 182.71,152.11"/>
    </edge>
    <edge id="north.270" from="north.270" to="north.315" priority="5">
        <lane id="north.270_0" index="0" allow="passenger" speed="13.89" length="44.96" width="3.50" shape="182.71,152.11 227.15,145.27"/>
    </edge>
    <edge id="north.315" from="north.315" to="north.360" priority="5" shape="227.42,147.00 248.13,143.81 249.97,143.38 251.71,142.66 253.33,141.68 254.77,140.46 256.00,139.03 256.99,137.42 257.71,135.67 258.15,133.84 258.30,131.95 258.53,124.94">
        <lane id="north.315_0" index="0" allow="passenger" speed="13.89" length="42.54" width="3.50" shape="227.15,145.27 247.80,142.09 249.43,141.71 250.92,141.09 252.31,140.25 253.53,139.21 254.58,137.99 255.43,136.62 256.04,135.13 256.42,133.56 256.55,131.85 256.78,124.88"/>
    </edge>
    <edge id="north.360" from="north.360" to="Te" priority="5">
        <lane id="north.360_0" index="0" allow="passenger" speed="13.89" length="32.83" width="3.50" shape="256.78,124.88 257.85,92.07"/>
    </edge>
    <edge id="north.45" from="north.45" to="north.90" priority="5" shape="0.00,134.97 0.00,168.00 0.15,169.87 0.58,171.70 1.30,173.44 2.28,175.04 3.50,176.47 4.92,177.69 5.49,178.04">
        <lane id="north.45_0" index="0" allow="passenger" speed="13.89" length="43.03" width="3.50" shape="1.75,134.97 1.75,167.93 1.88,169.60 2.25,171.16 2.86,172.64 3.70,174.01 4.74,175.23 5.95,176.27 6.28,176.47"/>
    </edge>
    <edge id="north.90" from="north.90" to="north.135" priority="5" shape="5.49,178.04 6.52,178.68 8.25,179.40 10.08,179.84 11.95,180.00 13.82,179.86 49.64,174.35">
        <lane id="north.90_0" index="0" allow="passenger" speed="13.89" length="43.57" width="3.50" shape="6.54,176.63 7.32,177.12 8.79,177.73 10.36,178.11 11.96,178.24 13.62,178.12 49.37,172.62"/>
    </edge>
    <edge id="south" from="Tw" to="south.47" priority="5">
        <lane id="south_0" index="0" allow="passenger" speed="13.89" length="35.32" width="3.50" shape="-1.75,78.69 -1.75,43.37"/>
    </edge>
    <edge id="south.140" from="south.140" to="south.187" priority="5">
        <lane id="south.140_0" index="0" allow="passenger" speed="13.89" length="46.63" width="3.50" shape="55.06,-1.75 101.69,-1.75"/>
    </edge>
    <edge id="south.187" from="south.187" to="south.233" priority="5">
        <lane id="south.187_0" index="0" allow="passenger" speed="13.89" length="46.62" width="3.50" shape="101.69,-1.75 148.31,-1.75"/>
    </edge>
    <edge id="south.233" from="south.233" to="south.280" priority="5">
        <lane id="south.233_0" index="0" allow="passenger" speed="13.89" length="46.63" width="3.50" shape="148.31,-1.75 194.94,-1.75"/>
    </edge>
    <edge id="south.280" from="south.280" to="south.326" priority="5">
        <lane id="south.280_0" index="0" allow="passenger" speed="13.89" length="46.63" width="3.50" shape="194.94,-1.75 241.57,-1.75"/>
    </edge>
    <edge id="south.326" from="south.326" to="south.373" priority="5" shape="241.57,0.00 248.00,0.00 249.88,0.15 251.71,0.59 253.45,1.31 255.05,2.29 256.48,3.51 257.71,4.95 258.69,6.55 259.41,8.29 259.85,10.12 260.00,12.00 260.00,33.37">
        <lane id="south.326_0" index="0" allow="passenger" speed="13.89" length="49.38" width="3.50" shape="241.57,-1.75 248.07,-1.75 250.16,-1.58 252.25,-1.08 254.25,-0.25 256.08,0.87 257.72,2.27 259.13,3.92 260.25,5.75 261.08,7.75 261.58,9.84 261.75,11.93 261.75,33.37"/>
    </edge>
    <edge id="south.373" from="south.373" to="Te" priority="5">
        <lane id="south.373_0" index="0" allow="passenger" speed="13.89" length="35.57" width="3.50" shape="261.75,33.37 261.75,68.94"/>
    </edge>
    <edge id="south.47" from="south.47" to="south.93" priority="5" shape="0.00,43.37 0.00,12.00 0.15,10.12 0.59,8.29 1.31,6.55 2.29,4.95 3.51,3.51 4.95,2.29 6.55,1.31 8.29,0.59 8.48,0.54">
        <lane id="south.47_0" index="0" allow="passenger" speed="13.89" length="48.34" width="3.50" shape="-1.75,43.37 -1.75,11.93 -1.58,9.84 -1.08,7.75 -0.25,5.75 0.87,3.92 2.27,2.27 3.92,0.87 5.75,-0.25 7.48,-0.97"/>
    </edge>
    <edge id="south.93" from="south.93" to="south.140" priority="5" shape="8.48,0.54 10.12,0.15 12.00,0.00 55.06,0.00">
        <lane id="south.93_0" index="0" allow="passenger" speed="13.89" length="46.87" width="3.50" shape="8.24,-1.20 9.85,-1.58 11.93,-1.75 55.06,-1.75"/>
    </edge>

    <junction id="Te" type="priority" x="260.00" y="80.00" incLanes="south.373_0 mid.217_0 north.360_0" intLanes=":Te_0_0 :Te_6_0 :Te_2_0 :Te_3_0 :Te_4_0 :Te_5_0" shape="263.50,68.94 256.50,68.94 256.06,72.16 255.50,73.52 254.72,74.71 253.72,75.73 252.50,76.59 251.06,77.28 249.39,77.80 247.50,78.15 248.44,85.09 251.56,85.06 252.81,85.38 253.87,85.93 254.72,86.70 255.37,87.69 255.82,88.91 256.06,90.35 256.11,92.02 263.10,92.25" radius="8.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="Tw" type="priority" x="0.00" y="90.00" incLanes="-north.360_0 -mid.217_0 -south.373_0" intLanes=":Tw_0_0 :Tw_6_0 :Tw_2_0 :Tw_3_0 :Tw_4_0 :Tw_5_0" shape="-3.50,101.71 3.50,101.71 3.89,98.57 4.39,97.31 5.08,96.27 5.97,95.43 7.05,94.80 8.33,94.38 9.81,94.17 11.49,94.16 11.89,87.18 8.57,86.59 7.23,86.02 6.09,85.26 5.16,84.32 4.43,83.19 3.91,81.88 3.60,80.38 3.50,78.69 -3.50,78.69" radius="8.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="mid.130" type="priority" x="130.31" y="92.99" incLanes="-mid.87_0 mid.87_0" intLanes=":mid.130_0_0 :mid.130_1_0" shape="130.61,96.48 130.31,89.49 130.04,89.50 130.29,96.49" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.174" type="priority" x="173.68" y="90.23" incLanes="-mid.43_0 mid.130_0" intLanes=":mid.174_0_0 :mid.174_1_0" shape="174.14,93.70 173.51,86.73 173.24,86.75 173.83,93.73" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.217" type="priority" x="216.90" y="85.64" incLanes="-mid_0 mid.174_0" intLanes=":mid.217_0_0 :mid.217_1_0" shape="217.48,89.09 216.62,82.15 216.33,82.18 217.17,89.13" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.43" type="priority" x="43.40" y="92.34" incLanes="-mid.174_0 mid_0" intLanes=":mid.43_0_0 :mid.43_1_0" shape="43.40,95.84 43.70,88.85 43.42,88.84 43.08,95.83" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="mid.87" type="priority" x="86.85" y="93.59" incLanes="-mid.130_0 mid.43_0" intLanes=":mid.87_0_0 :mid.87_1_0" shape="86.98,97.09 87.02,90.09 86.74,90.09 86.66,97.09" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.135" type="priority" x="49.64" y="174.35" incLanes="-north.225_0 north.90_0" intLanes=":north.135_0_0 :north.135_1_0" shape="50.17,177.81 49.11,170.89 50.17,177.81" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.180" type="priority" x="94.09" y="167.51" incLanes="-north.180_0 north.135_0" intLanes=":north.180_0_0 :north.180_1_0" shape="94.62,170.97 93.56,164.05 94.62,170.97" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.225" type="priority" x="138.53" y="160.67" incLanes="-north.135_0 north.180_0" intLanes=":north.225_0_0 :north.225_1_0" shape="139.06,164.13 138.00,157.21 139.06,164.13" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.270" type="priority" x="182.98" y="153.84" incLanes="-north.90_0 north.225_0" intLanes=":north.270_0_0 :north.270_1_0" shape="183.51,157.30 182.45,150.38 183.51,157.30" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.315" type="priority" x="227.42" y="147.00" incLanes="-north.45_0 north.270_0" intLanes=":north.315_0_0 :north.315_1_0" shape="227.95,150.46 226.89,143.54 227.95,150.46" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.360" type="priority" x="258.53" y="124.94" incLanes="-north_0 north.315_0" intLanes=":north.360_0_0 :north.360_1_0" shape="262.03,125.05 255.03,124.83 262.03,125.06" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.45" type="priority" x="0.00" y="134.97" incLanes="-north.315_0 north_0" intLanes=":north.45_0_0 :north.45_1_0" shape="-3.50,134.97 3.50,134.97 -3.50,134.97" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="north.90" type="priority" x="5.49" y="178.04" incLanes="-north.270_0 north.45_0" intLanes=":north.90_0_0 :north.90_1_0" shape="3.77,181.09 7.46,175.15 7.19,174.98 3.53,180.94" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.140" type="priority" x="55.06" y="0.00" incLanes="-south.233_0 south.93_0" intLanes=":south.140_0_0 :south.140_1_0" shape="55.06,3.50 55.06,-3.50 55.06,3.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.187" type="priority" x="101.69" y="0.00" incLanes="-south.187_0 south.140_0" intLanes=":south.187_0_0 :south.187_1_0" shape="101.69,3.50 101.69,-3.50 101.69,3.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.233" type="priority" x="148.31" y="0.00" incLanes="-south.140_0 south.187_0" intLanes=":south.233_0_0 :south.233_1_0" shape="148.31,3.50 148.31,-3.50 148.31,3.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.280" type="priority" x="194.94" y="0.00" incLanes="-south.93_0 south.233_0" intLanes=":south.280_0_0 :south.280_1_0" shape="194.94,3.50 194.94,-3.50 194.94,3.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.326" type="priority" x="241.57" y="0.00" incLanes="-south.47_0 south.280_0" intLanes=":south.326_0_0 :south.326_1_0" shape="241.57,3.50 241.57,-3.50 241.57,3.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.373" type="priority" x="260.00" y="33.37" incLanes="-south_0 south.326_0" intLanes=":south.373_0_0 :south.373_1_0" shape="256.50,33.37 263.50,33.37 256.50,33.37" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.47" type="priority" x="0.00" y="43.37" incLanes="south_0 -south.326_0" intLanes=":south.47_0_0 :south.47_1_0" shape="-3.50,43.37 3.50,43.37 -3.50,43.37" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="south.93" type="priority" x="8.48" y="0.54" incLanes="-south.280_0 south.47_0" intLanes=":south.93_0_0 :south.93_1_0" shape="9.46,3.91 7.84,-2.90 7.45,-2.81 7.36,-2.79 7.27,-2.76 7.19,-2.73 7.09,-2.70 6.82,-2.59" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":Te_6_0" type="internal" x="260.90" y="74.56" incLanes=":Te_1_0 north.360_0" intLanes=":Te_3_0 :Te_4_0 :Te_5_0"/>
    <junction id=":Tw_6_0" type="internal" x="-0.92" y="95.93" incLanes=":Tw_1_0 -south.373_0" intLanes=":Tw_3_0 :Tw_4_0 :Tw_5_0"/>

    <connection from="-mid" to="-mid.43" fromLane="0" toLane="0" via=":mid.217_0_0" dir="s" state="M"/>
    <connection from="-mid.130" to="-mid.174" fromLane="0" toLane="0" via=":mid.87_0_0" dir="s" state="M"/>
    <connection from="-mid.174" to="-mid.217" fromLane="0" toLane="0" via=":mid.43_0_0" dir="s" state="M"/>
    <connection from="-mid.217" to="north" fromLane="0" toLane="0" via=":Tw_2_0" dir="r" state="m"/>
    <connection from="-mid.217" to="south" fromLane="0" toLane="0" via=":Tw_3_0" dir="l" state="m"/>
    <connection from="-mid.43" to="-mid.87" fromLane="0" toLane="0" via=":mid.174_0_0" dir="s" state="M"/>
    <connection from="-mid.87" to="-mid.130" fromLane="0" toLane="0" via=":mid.130_0_0" dir="s" state="M"/>
    <connection from="-north" to="-north.45" fromLane="0" toLane="0" via=":north.360_0_0" dir="s" state="M"/>
    <connection from="-north.135" to="-north.180" fromLane="0" toLane="0" via=":north.225_0_0" dir="s" state="M"/>
    <connection from="-north.180" to="-north.225" fromLane="0" toLane="0" via=":north.180_0_0" dir="s" state="M"/>
    <connection from="-north.225" to="-north.270" fromLane="0" toLane="0" via=":north.135_0_0" dir="s" state="M"/>
    <connection from="-north.270" to="-north.315" fromLane="0" toLane="0" via=":north.90_0_0" dir="s" state="M"/>
    <connection from="-north.315" to="-north.360" fromLane="0" toLane="0" via=":north.45_0_0" dir="s" state="M"/>
    <connection from="-north.360" to="south" fromLane="0" toLane="0" via=":Tw_0_0" dir="s" state="M"/>
    <connection from="-north.360" to="mid" fromLane="0" toLane="0" via=":Tw_1_0" dir="l" state="m"/>
    <connection from="-north.45" to="-north.90" fromLane="0" toLane="0" via=":north.315_0_0" dir="s" state="M"/>
    <connection from="-north.90" to="-north.135" fromLane="0" toLane="0" via=":north.270_0_0" dir="s" state="M"/>
    <connection from="-south" to="-south.47" fromLane="0" toLane="0" via=":south.373_0_0" dir="s" state="M"/>
    <connection from="-south.140" to="-south.187" fromLane="0" toLane="0" via=":south.233_0_0" dir="s" state="M"/>
    <connection from="-south.187" to="-south.233" fromLane="0" toLane="0" via=":south.187_0_0" dir="s" state="M"/>
    <connection from="-south.233" to="-south.280" fromLane="0" toLane="0" via=":south.140_0_0" dir="s" state="M"/>
    <connection from="-south.280" to="-south.326" fromLane="0" toLane="0" via=":south.93_0_0" dir="s" state="M"/>
    <connection from="-south.326" to="-south.373" fromLane="0" toLane="0" via=":south.47_1_0" dir="s" state="M"/>
    <connection from="-south.373" to="mid" fromLane="0" toLane="0" via=":Tw_4_0" dir="r" state="M"/>
    <connection from="-south.373" to="north" fromLane="0" toLane="0" via=":Tw_5_0" dir="s" state="M"/>
    <connection from="-south.47" to="-south.93" fromLane="0" toLane="0" via=":south.326_0_0" dir="s" state="M"/>
    <connection from="-south.93" to="-south.140" fromLane="0" toLane="0" via=":south.280_0_0" dir="s" state="M"/>
    <connection from="mid" to="mid.43" fromLane="0" toLane="0" via=":mid.43_1_0" dir="s" state="M"/>
    <connection from="mid.130" to="mid.174" fromLane="0" toLane="0" via=":mid.174_1_0" dir="s" state="M"/>
    <connection from="mid.174" to="mid.217" fromLane="0" toLane="0" via=":mid.217_1_0" dir="s" state="M"/>
    <connection from="mid.217" to="-south" fromLane="0" toLane="0" via=":Te_2_0" dir="r" state="m"/>
    <connection from="mid.217" to="-north" fromLane="0" toLane="0" via=":Te_3_0" dir="l" state="m"/>
    <connection from="mid.43" to="mid.87" fromLane="0" toLane="0" via=":mid.87_1_0" dir="s" state="M"/>
    <connection from="mid.87" to="mid.130" fromLane="0" toLane="0" via=":mid.130_1_0" dir="s" state="M"/>
    <connection from="north" to="north.45" fromLane="0" toLane="0" via=":north.45_1_0" dir="s" state="M"/>
    <connection from="north.135" to="north.180" fromLane="0" toLane="0" via=":north.180_1_0" dir="s" state="M"/>
    <connection from="north.180" to="north.225" fromLane="0" toLane="0" via=":north.225_1_0" dir="s" state="M"/>
    <connection from="north.225" to="north.270" fromLane="0" toLane="0" via=":north.270_1_0" dir="s" state="M"/>
    <connection from="north.270" to="north.315" fromLane="0" toLane="0" via=":north.315_1_0" dir="s" state="M"/>
    <connection from="north.315" to="north.360" fromLane="0" toLane="0" via=":north.360_1_0" dir="s" state="M"/>
    <connection from="north.360" to="-mid" fromLane="0" toLane="0" via=":Te_4_0" dir="r" state="M"/>
    <connection from="north.360" to="-south" fromLane="0" toLane="0" via=":Te_5_0" dir="s" state="M"/>
    <connection from="north.45" to="north.90" fromLane="0" toLane="0" via=":north.90_1_0" dir="s" state="M"/>
    <connection from="north.90" to="north.135" fromLane="0" toLane="0" via=":north.135_1_0" dir="s" state="M"/>
    <connection from="south" to="south.47" fromLane="0" toLane="0" via=":south.47_0_0" dir="s" state="M"/>
    <connection from="south.140" to="south.187" fromLane="0" toLane="0" via=":south.187_1_0" dir="s" state="M"/>
    <connection from="south.187" to="south.233" fromLane="0" toLane="0" via=":south.233_1_0" dir="s" state="M"/>
    <connection from="south.233" to="south.280" fromLane="0" toLane="0" via=":south.280_1_0" dir="s" state="M"/>
    <connection from="south.280" to="south.326" fromLane="0" toLane="0" via=":south.326_1_0" dir="s" state="M"/>
    <connection from="south.326" to="south.373" fromLane="0" toLane="0" via=":south.373_1_0" dir="s" state="M"/>
    <connection from="south.373" to="-north" fromLane="0" toLane="0" via=":Te_0_0" dir="s" state="M"/>
    <connection from="south.373" to="-mid" fromLane="0" toLane="0" via=":Te_1_0" dir="l" state="m"/>
    <connection from="south.47" to="south.93" fromLane="0" toLane="0" via=":south.93_1_0" dir="s" state="M"/>
    <connection from="south.93" to="south.140" fromLane="0" toLane="0" via=":south.140_1_0" dir="s" state="M"/>

    <connection from=":Te_0" to="-north" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Te_1" to="-mid" fromLane="0" toLane="0" via=":Te_6_0" dir="l" state="m"/>
    <connection from=":Te_6" to="-mid" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Te_2" to="-south" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Te_3" to="-north" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Te_4" to="-mid" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Te_5" to="-south" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Tw_0" to="south" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Tw_1" to="mid" fromLane="0" toLane="0" via=":Tw_6_0" dir="l" state="m"/>
    <connection from=":Tw_6" to="mid" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Tw_2" to="north" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Tw_3" to="south" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Tw_4" to="mid" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Tw_5" to="north" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.130_0" to="-mid.130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.130_1" to="mid.130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.174_0" to="-mid.87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.174_1" to="mid.174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.217_0" to="-mid.43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.217_1" to="mid.217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.43_0" to="-mid.217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.43_1" to="mid.43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.87_0" to="-mid.174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid.87_1" to="mid.87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.135_0" to="-north.270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.135_1" to="north.135" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.180_0" to="-north.225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.180_1" to="north.180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.225_0" to="-north.180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.225_1" to="north.225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.270_0" to="-north.135" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.270_1" to="north.270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.315_0" to="-north.90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.315_1" to="north.315" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.360_0" to="-north.45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.360_1" to="north.360" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.45_0" to="-north.360" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.45_1" to="north.45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.90_0" to="-north.315" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":north.90_1" to="north.90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.140_0" to="-south.280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.140_1" to="south.140" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.187_0" to="-south.233" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.187_1" to="south.187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.233_0" to="-south.187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.233_1" to="south.233" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.280_0" to="-south.140" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.280_1" to="south.280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.326_0" to="-south.93" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.326_1" to="south.326" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.373_0" to="-south.47" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.373_1" to="south.373" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.47_0" to="south.47" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.47_1" to="-south.373" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.93_0" to="-south.326" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":south.93_1" to="south.93" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
