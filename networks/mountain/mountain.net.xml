<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T15:29:31.081390+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="mountain.nod.xml"/>
        <edge-files value="mountain.edg.xml"/>
    </input>

    <output>
        <write-license value="false"/>
        <output-file value="mountain.net.xml.58iqqp2h.tmp"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,900.00,500.00" origBoundary="-0.00,0.00,900.00,500.00" projParameter="!"/>

    <edge id=":N_0" function="internal">
        <lane id=":N_0_0" index="0" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="461.50,505.25,24.95 438.50,505.25,25.05"/>
        <lane id=":N_0_1" index="1" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="461.50,501.75,24.95 438.50,501.75,25.05"/>
    </edge>
    <edge id=":N_2" function="internal">
        <lane id=":N_2_0" index="0" allow="passenger" speed="10.33" length="4.86" width="3.50" shape="461.50,501.75,24.95 456.71,500.89,24.96"/>
    </edge>
    <edge id=":N_8" function="internal">
        <lane id=":N_8_0" index="0" allow="passenger" speed="10.33" length="19.39" width="3.50" shape="456.71,500.89,24.96 455.70,500.70,24.97 451.56,497.56,24.98 449.08,492.33,24.99 448.25,485.00,25.00"/>
    </edge>
    <edge id=":N_3" function="internal">
        <lane id=":N_3_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="451.75,485.00,25.00 452.36,489.27,24.99 454.19,492.31,24.98 457.23,494.14,24.97 461.50,494.75,24.95"/>
    </edge>
    <edge id=":N_4" function="internal">
        <lane id=":N_4_0" index="0" allow="passenger" speed="10.33" length="24.26" width="3.50" shape="451.75,485.00,25.00 450.92,492.33,25.01 448.44,497.56,25.02 444.30,500.70,25.03 438.50,501.75,25.05"/>
    </edge>
    <edge id=":N_5" function="internal">
        <lane id=":N_5_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="438.50,494.75,25.05 442.77,494.14,25.03 445.81,492.31,25.02 447.64,489.27,25.01 448.25,485.00,25.00"/>
    </edge>
    <edge id=":N_6" function="internal">
        <lane id=":N_6_0" index="0" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="438.50,494.75,25.05 461.50,494.75,24.95"/>
        <lane id=":N_6_1" index="1" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="438.50,498.25,25.05 461.50,498.25,24.95"/>
    </edge>
    <edge id=":S_0" function="internal">
        <lane id=":S_0_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="448.25,15.00,25.00 447.64,10.73,25.01 445.81,7.69,25.02 442.77,5.86,25.03 438.50,5.25,25.05"/>
    </edge>
    <edge id=":S_1" function="internal">
        <lane id=":S_1_0" index="0" allow="passenger" speed="10.33" length="24.26" width="3.50" shape="448.25,15.00,25.00 449.08,7.67,24.99 451.56,2.44,24.98 455.70,-0.70,24.97 461.50,-1.75,24.95"/>
    </edge>
    <edge id=":S_2" function="internal">
        <lane id=":S_2_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="461.50,5.25,24.95 457.23,5.86,24.97 454.19,7.69,24.98 452.36,10.73,24.99 451.75,15.00,25.00"/>
    </edge>
    <edge id=":S_3" function="internal">
        <lane id=":S_3_0" index="0" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="461.50,5.25,24.95 438.50,5.25,25.05"/>
        <lane id=":S_3_1" index="1" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="461.50,1.75,24.95 438.50,1.75,25.05"/>
    </edge>
    <edge id=":S_5" function="internal">
        <lane id=":S_5_0" index="0" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="438.50,-5.25,25.05 461.50,-5.25,24.95"/>
        <lane id=":S_5_1" index="1" allow="passenger" speed="22.22" length="23.00" width="3.50" shape="438.50,-1.75,25.05 461.50,-1.75,24.95"/>
    </edge>
    <edge id=":S_7" function="internal">
        <lane id=":S_7_0" index="0" allow="passenger" speed="10.33" length="4.86" width="3.50" shape="438.50,-1.75,25.05 443.29,-0.89,25.04"/>
    </edge>
    <edge id=":S_8" function="internal">
        <lane id=":S_8_0" index="0" allow="passenger" speed="10.33" length="19.39" width="3.50" shape="443.29,-0.89,25.04 444.30,-0.70,25.03 448.44,2.44,25.02 450.92,7.67,25.01 451.75,15.00,25.00"/>
    </edge>
    <edge id=":T1_0" function="internal">
        <lane id=":T1_0_0" index="0" allow="passenger" speed="13.89" length="23.00" width="3.50" shape="461.50,151.75,25.00 438.50,151.75,25.00"/>
    </edge>
    <edge id=":T1_1" function="internal">
        <lane id=":T1_1_0" index="0" allow="passenger" speed="9.73" length="5.86" width="3.50" shape="461.50,151.75,25.00 455.70,150.92,25.00"/>
    </edge>
    <edge id=":T1_6" function="internal">
        <lane id=":T1_6_0" index="0" allow="passenger" speed="9.73" length="15.51" width="3.50" shape="455.70,150.92,25.00 451.56,148.44,25.00 449.08,144.30,25.00 448.25,138.50,25.00"/>
    </edge>
    <edge id=":T1_2" function="internal">
        <lane id=":T1_2_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="451.75,138.50,25.00 452.36,142.77,25.00 454.19,145.81,25.00 457.23,147.64,25.00 461.50,148.25,25.00"/>
    </edge>
    <edge id=":T1_3" function="internal">
        <lane id=":T1_3_0" index="0" allow="passenger" speed="9.73" length="21.37" width="3.50" shape="451.75,138.50,25.00 450.92,144.30,25.00 448.44,148.44,25.00 444.30,150.92,25.00 438.50,151.75,25.00"/>
    </edge>
    <edge id=":T1_4" function="internal">
        <lane id=":T1_4_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="438.50,148.25,25.00 442.77,147.64,25.00 445.81,145.81,25.00 447.64,142.77,25.00 448.25,138.50,25.00"/>
    </edge>
    <edge id=":T1_5" function="internal">
        <lane id=":T1_5_0" index="0" allow="passenger" speed="13.89" length="23.00" width="3.50" shape="438.50,148.25,25.00 461.50,148.25,25.00"/>
    </edge>
    <edge id=":T2_0" function="internal">
        <lane id=":T2_0_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="448.25,361.50,25.00 447.64,357.23,25.00 445.81,354.19,25.00 442.77,352.36,25.00 438.50,351.75,25.00"/>
    </edge>
    <edge id=":T2_1" function="internal">
        <lane id=":T2_1_0" index="0" allow="passenger" speed="9.73" length="21.37" width="3.50" shape="448.25,361.50,25.00 449.08,355.70,25.00 451.56,351.56,25.00 455.70,349.08,25.00 461.50,348.25,25.00"/>
    </edge>
    <edge id=":T2_2" function="internal">
        <lane id=":T2_2_0" index="0" allow="passenger" speed="8.42" length="15.72" width="3.50" shape="461.50,351.75,25.00 457.23,352.36,25.00 454.19,354.19,25.00 452.36,357.23,25.00 451.75,361.50,25.00"/>
    </edge>
    <edge id=":T2_3" function="internal">
        <lane id=":T2_3_0" index="0" allow="passenger" speed="13.89" length="23.00" width="3.50" shape="461.50,351.75,25.00 438.50,351.75,25.00"/>
    </edge>
    <edge id=":T2_4" function="internal">
        <lane id=":T2_4_0" index="0" allow="passenger" speed="13.89" length="23.00" width="3.50" shape="438.50,348.25,25.00 461.50,348.25,25.00"/>
    </edge>
    <edge id=":T2_5" function="internal">
        <lane id=":T2_5_0" index="0" allow="passenger" speed="9.73" length="5.86" width="3.50" shape="438.50,348.25,25.00 444.30,349.08,25.00"/>
    </edge>
    <edge id=":T2_6" function="internal">
        <lane id=":T2_6_0" index="0" allow="passenger" speed="9.73" length="15.51" width="3.50" shape="444.30,349.08,25.00 448.44,351.56,25.00 450.92,355.70,25.00 451.75,361.50,25.00"/>
    </edge>
    <edge id=":loop_e.1028_0" function="internal">
        <lane id=":loop_e.1028_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,505.25,13.71 694.36,505.25,13.71"/>
        <lane id=":loop_e.1028_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,501.75,13.71 694.36,501.75,13.71"/>
    </edge>
    <edge id=":loop_e.1028_2" function="internal">
        <lane id=":loop_e.1028_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,494.75,13.71 694.36,494.75,13.71"/>
        <lane id=":loop_e.1028_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,498.25,13.71 694.36,498.25,13.71"/>
    </edge>
    <edge id=":loop_e.1077_0" function="internal">
        <lane id=":loop_e.1077_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,505.25,16.95 645.54,505.25,16.95"/>
        <lane id=":loop_e.1077_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,501.75,16.95 645.54,501.75,16.95"/>
    </edge>
    <edge id=":loop_e.1077_2" function="internal">
        <lane id=":loop_e.1077_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,494.75,16.95 645.54,494.75,16.95"/>
        <lane id=":loop_e.1077_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,498.25,16.95 645.54,498.25,16.95"/>
    </edge>
    <edge id=":loop_e.1125_0" function="internal">
        <lane id=":loop_e.1125_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,505.25,20.01 596.70,505.25,20.01"/>
        <lane id=":loop_e.1125_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,501.75,20.01 596.70,501.75,20.01"/>
    </edge>
    <edge id=":loop_e.1125_2" function="internal">
        <lane id=":loop_e.1125_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,494.75,20.01 596.70,494.75,20.01"/>
        <lane id=":loop_e.1125_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,498.25,20.01 596.70,498.25,20.01"/>
    </edge>
    <edge id=":loop_e.1174_0" function="internal">
        <lane id=":loop_e.1174_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,505.25,22.57 547.83,505.25,22.57"/>
        <lane id=":loop_e.1174_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,501.75,22.57 547.83,501.75,22.57"/>
    </edge>
    <edge id=":loop_e.1174_2" function="internal">
        <lane id=":loop_e.1174_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,494.75,22.57 547.83,494.75,22.57"/>
        <lane id=":loop_e.1174_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,498.25,22.57 547.83,498.25,22.57"/>
    </edge>
    <edge id=":loop_e.1223_0" function="internal">
        <lane id=":loop_e.1223_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,505.25,24.34 498.93,505.25,24.34"/>
        <lane id=":loop_e.1223_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,501.75,24.34 498.93,501.75,24.34"/>
    </edge>
    <edge id=":loop_e.1223_2" function="internal">
        <lane id=":loop_e.1223_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,494.75,24.34 498.93,494.75,24.34"/>
        <lane id=":loop_e.1223_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,498.25,24.34 498.93,498.25,24.34"/>
    </edge>
    <edge id=":loop_e.147_0" function="internal">
        <lane id=":loop_e.147_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,5.25,20.01 596.70,5.25,20.01"/>
        <lane id=":loop_e.147_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,1.75,20.01 596.70,1.75,20.01"/>
    </edge>
    <edge id=":loop_e.147_2" function="internal">
        <lane id=":loop_e.147_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,-5.25,20.01 596.70,-5.25,20.01"/>
        <lane id=":loop_e.147_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="596.70,-1.75,20.01 596.70,-1.75,20.01"/>
    </edge>
    <edge id=":loop_e.196_0" function="internal">
        <lane id=":loop_e.196_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,5.25,16.95 645.54,5.25,16.95"/>
        <lane id=":loop_e.196_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,1.75,16.95 645.54,1.75,16.95"/>
    </edge>
    <edge id=":loop_e.196_2" function="internal">
        <lane id=":loop_e.196_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,-5.25,16.95 645.54,-5.25,16.95"/>
        <lane id=":loop_e.196_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="645.54,-1.75,16.95 645.54,-1.75,16.95"/>
    </edge>
    <edge id=":loop_e.245_0" function="internal">
        <lane id=":loop_e.245_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,5.25,13.71 694.36,5.25,13.71"/>
        <lane id=":loop_e.245_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,1.75,13.71 694.36,1.75,13.71"/>
    </edge>
    <edge id=":loop_e.245_2" function="internal">
        <lane id=":loop_e.245_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,-5.25,13.71 694.36,-5.25,13.71"/>
        <lane id=":loop_e.245_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="694.36,-1.75,13.71 694.36,-1.75,13.71"/>
    </edge>
    <edge id=":loop_e.294_0" function="internal">
        <lane id=":loop_e.294_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,5.25,10.59 743.20,5.25,10.59"/>
        <lane id=":loop_e.294_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,1.75,10.59 743.20,1.75,10.59"/>
    </edge>
    <edge id=":loop_e.294_2" function="internal">
        <lane id=":loop_e.294_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,-5.25,10.59 743.20,-5.25,10.59"/>
        <lane id=":loop_e.294_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,-1.75,10.59 743.20,-1.75,10.59"/>
    </edge>
    <edge id=":loop_e.343_0" function="internal">
        <lane id=":loop_e.343_0_0" index="0" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="790.16,10.94,7.92 789.94,10.87,7.94"/>
        <lane id=":loop_e.343_0_1" index="1" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="791.15,7.58,7.92 790.89,7.50,7.94"/>
    </edge>
    <edge id=":loop_e.343_2" function="internal">
        <lane id=":loop_e.343_2_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="792.80,0.77,7.94 793.14,0.87,7.92"/>
        <lane id=":loop_e.343_2_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="791.84,4.14,7.94 792.15,4.22,7.92"/>
    </edge>
    <edge id=":loop_e.391_0" function="internal">
        <lane id=":loop_e.391_0_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="832.56,31.11,6.12 832.41,31.00,6.12"/>
        <lane id=":loop_e.391_0_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="834.58,28.25,6.12 834.38,28.11,6.12"/>
    </edge>
    <edge id=":loop_e.391_2" function="internal">
        <lane id=":loop_e.391_2_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="838.31,22.32,6.12 838.63,22.54,6.12"/>
        <lane id=":loop_e.391_2_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="836.35,25.21,6.12 836.61,25.39,6.12"/>
    </edge>
    <edge id=":loop_e.440_0" function="internal">
        <lane id=":loop_e.440_0_0" index="0" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="866.32,63.85,5.25 866.19,63.68,5.25"/>
        <lane id=":loop_e.440_0_1" index="1" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="869.14,61.78,5.25 868.99,61.57,5.25"/>
    </edge>
    <edge id=":loop_e.440_2" function="internal">
        <lane id=":loop_e.440_2_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="874.57,57.35,5.25 874.79,57.65,5.25"/>
        <lane id=":loop_e.440_2_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="871.78,59.46,5.25 871.97,59.71,5.25"/>
    </edge>
    <edge id=":loop_e.489_0" function="internal">
        <lane id=":loop_e.489_0_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="887.78,105.65,5.01 887.72,105.47,5.01"/>
        <lane id=":loop_e.489_0_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="891.12,104.61,5.01 891.04,104.37,5.01"/>
    </edge>
    <edge id=":loop_e.489_2" function="internal">
        <lane id=":loop_e.489_2_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="897.69,102.16,5.01 897.80,102.52,5.01"/>
        <lane id=":loop_e.489_2_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="894.37,103.26,5.01 894.46,103.56,5.01"/>
    </edge>
    <edge id=":loop_e.49_0" function="internal">
        <lane id=":loop_e.49_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,5.25,24.34 498.93,5.25,24.34"/>
        <lane id=":loop_e.49_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,1.75,24.34 498.93,1.75,24.34"/>
    </edge>
    <edge id=":loop_e.49_2" function="internal">
        <lane id=":loop_e.49_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,-5.25,24.34 498.93,-5.25,24.34"/>
        <lane id=":loop_e.49_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="498.93,-1.75,24.34 498.93,-1.75,24.34"/>
    </edge>
    <edge id=":loop_e.538_0" function="internal">
        <lane id=":loop_e.538_0_0" index="0" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="894.75,152.28,5.00 894.75,151.99,5.00"/>
        <lane id=":loop_e.538_0_1" index="1" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="898.25,152.28,5.00 898.25,151.98,5.00"/>
    </edge>
    <edge id=":loop_e.538_2" function="internal">
        <lane id=":loop_e.538_2_0" index="0" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="905.25,151.97,5.00 905.25,152.28,5.00"/>
        <lane id=":loop_e.538_2_1" index="1" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="901.75,151.98,5.00 901.75,152.28,5.00"/>
    </edge>
    <edge id=":loop_e.587_0" function="internal">
        <lane id=":loop_e.587_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="894.75,201.07,5.00 894.75,201.07,5.00"/>
        <lane id=":loop_e.587_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="898.25,201.07,5.00 898.25,201.07,5.00"/>
    </edge>
    <edge id=":loop_e.587_2" function="internal">
        <lane id=":loop_e.587_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="905.25,201.07,5.00 905.25,201.07,5.00"/>
        <lane id=":loop_e.587_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="901.75,201.07,5.00 901.75,201.07,5.00"/>
    </edge>
    <edge id=":loop_e.636_0" function="internal">
        <lane id=":loop_e.636_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="894.75,250.00,5.00 894.75,250.00,5.00"/>
        <lane id=":loop_e.636_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="898.25,250.00,5.00 898.25,250.00,5.00"/>
    </edge>
    <edge id=":loop_e.636_2" function="internal">
        <lane id=":loop_e.636_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="905.25,250.00,5.00 905.25,250.00,5.00"/>
        <lane id=":loop_e.636_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="901.75,250.00,5.00 901.75,250.00,5.00"/>
    </edge>
    <edge id=":loop_e.685_0" function="internal">
        <lane id=":loop_e.685_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="894.75,298.93,5.00 894.75,298.93,5.00"/>
        <lane id=":loop_e.685_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="898.25,298.93,5.00 898.25,298.93,5.00"/>
    </edge>
    <edge id=":loop_e.685_2" function="internal">
        <lane id=":loop_e.685_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="905.25,298.93,5.00 905.25,298.93,5.00"/>
        <lane id=":loop_e.685_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="901.75,298.93,5.00 901.75,298.93,5.00"/>
    </edge>
    <edge id=":loop_e.734_0" function="internal">
        <lane id=":loop_e.734_0_0" index="0" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="905.25,347.72,5.00 905.25,348.03,5.00"/>
        <lane id=":loop_e.734_0_1" index="1" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="901.75,347.72,5.00 901.75,348.02,5.00"/>
    </edge>
    <edge id=":loop_e.734_2" function="internal">
        <lane id=":loop_e.734_2_0" index="0" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="894.75,348.01,5.00 894.75,347.72,5.00"/>
        <lane id=":loop_e.734_2_1" index="1" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="898.25,348.02,5.00 898.25,347.72,5.00"/>
    </edge>
    <edge id=":loop_e.783_0" function="internal">
        <lane id=":loop_e.783_0_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="897.80,397.48,5.01 897.69,397.84,5.01"/>
        <lane id=":loop_e.783_0_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="894.46,396.44,5.01 894.37,396.74,5.01"/>
    </edge>
    <edge id=":loop_e.783_2" function="internal">
        <lane id=":loop_e.783_2_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="887.72,394.53,5.01 887.78,394.35,5.01"/>
        <lane id=":loop_e.783_2_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="891.04,395.63,5.01 891.12,395.39,5.01"/>
    </edge>
    <edge id=":loop_e.832_0" function="internal">
        <lane id=":loop_e.832_0_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="874.79,442.35,5.25 874.57,442.65,5.25"/>
        <lane id=":loop_e.832_0_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="871.97,440.29,5.25 871.78,440.54,5.25"/>
    </edge>
    <edge id=":loop_e.832_2" function="internal">
        <lane id=":loop_e.832_2_0" index="0" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="866.19,436.32,5.25 866.32,436.15,5.25"/>
        <lane id=":loop_e.832_2_1" index="1" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="868.99,438.43,5.25 869.14,438.22,5.25"/>
    </edge>
    <edge id=":loop_e.881_0" function="internal">
        <lane id=":loop_e.881_0_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="838.63,477.46,6.12 838.31,477.68,6.12"/>
        <lane id=":loop_e.881_0_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="836.61,474.61,6.12 836.35,474.79,6.12"/>
    </edge>
    <edge id=":loop_e.881_2" function="internal">
        <lane id=":loop_e.881_2_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="832.41,469.00,6.12 832.56,468.89,6.12"/>
        <lane id=":loop_e.881_2_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="834.38,471.89,6.12 834.58,471.75,6.12"/>
    </edge>
    <edge id=":loop_e.930_0" function="internal">
        <lane id=":loop_e.930_0_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="793.14,499.13,7.92 792.80,499.23,7.94"/>
        <lane id=":loop_e.930_0_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="792.15,495.78,7.92 791.84,495.86,7.94"/>
    </edge>
    <edge id=":loop_e.930_2" function="internal">
        <lane id=":loop_e.930_2_0" index="0" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="789.94,489.13,7.94 790.16,489.06,7.92"/>
        <lane id=":loop_e.930_2_1" index="1" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="790.89,492.50,7.94 791.15,492.42,7.92"/>
    </edge>
    <edge id=":loop_e.979_0" function="internal">
        <lane id=":loop_e.979_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,505.25,10.59 743.20,505.25,10.59"/>
        <lane id=":loop_e.979_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,501.75,10.59 743.20,501.75,10.59"/>
    </edge>
    <edge id=":loop_e.979_2" function="internal">
        <lane id=":loop_e.979_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,494.75,10.59 743.20,494.75,10.59"/>
        <lane id=":loop_e.979_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="743.20,498.25,10.59 743.20,498.25,10.59"/>
    </edge>
    <edge id=":loop_e.98_0" function="internal">
        <lane id=":loop_e.98_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,5.25,22.57 547.83,5.25,22.57"/>
        <lane id=":loop_e.98_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,1.75,22.57 547.83,1.75,22.57"/>
    </edge>
    <edge id=":loop_e.98_2" function="internal">
        <lane id=":loop_e.98_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,-5.25,22.57 547.83,-5.25,22.57"/>
        <lane id=":loop_e.98_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="547.83,-1.75,22.57 547.83,-1.75,22.57"/>
    </edge>
    <edge id=":loop_w.1028_0" function="internal">
        <lane id=":loop_w.1028_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,5.25,36.29 205.64,5.25,36.29"/>
        <lane id=":loop_w.1028_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,1.75,36.29 205.64,1.75,36.29"/>
    </edge>
    <edge id=":loop_w.1028_2" function="internal">
        <lane id=":loop_w.1028_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,-5.25,36.29 205.64,-5.25,36.29"/>
        <lane id=":loop_w.1028_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,-1.75,36.29 205.64,-1.75,36.29"/>
    </edge>
    <edge id=":loop_w.1077_0" function="internal">
        <lane id=":loop_w.1077_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,5.25,33.05 254.46,5.25,33.05"/>
        <lane id=":loop_w.1077_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,1.75,33.05 254.46,1.75,33.05"/>
    </edge>
    <edge id=":loop_w.1077_2" function="internal">
        <lane id=":loop_w.1077_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,-5.25,33.05 254.46,-5.25,33.05"/>
        <lane id=":loop_w.1077_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,-1.75,33.05 254.46,-1.75,33.05"/>
    </edge>
    <edge id=":loop_w.1125_0" function="internal">
        <lane id=":loop_w.1125_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,5.25,29.99 303.30,5.25,29.99"/>
        <lane id=":loop_w.1125_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,1.75,29.99 303.30,1.75,29.99"/>
    </edge>
    <edge id=":loop_w.1125_2" function="internal">
        <lane id=":loop_w.1125_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,-5.25,29.99 303.30,-5.25,29.99"/>
        <lane id=":loop_w.1125_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,-1.75,29.99 303.30,-1.75,29.99"/>
    </edge>
    <edge id=":loop_w.1174_0" function="internal">
        <lane id=":loop_w.1174_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,5.25,27.43 352.17,5.25,27.43"/>
        <lane id=":loop_w.1174_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,1.75,27.43 352.17,1.75,27.43"/>
    </edge>
    <edge id=":loop_w.1174_2" function="internal">
        <lane id=":loop_w.1174_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,-5.25,27.43 352.17,-5.25,27.43"/>
        <lane id=":loop_w.1174_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,-1.75,27.43 352.17,-1.75,27.43"/>
    </edge>
    <edge id=":loop_w.1223_0" function="internal">
        <lane id=":loop_w.1223_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,5.25,25.66 401.07,5.25,25.66"/>
        <lane id=":loop_w.1223_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,1.75,25.66 401.07,1.75,25.66"/>
    </edge>
    <edge id=":loop_w.1223_2" function="internal">
        <lane id=":loop_w.1223_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,-5.25,25.66 401.07,-5.25,25.66"/>
        <lane id=":loop_w.1223_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,-1.75,25.66 401.07,-1.75,25.66"/>
    </edge>
    <edge id=":loop_w.147_0" function="internal">
        <lane id=":loop_w.147_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,505.25,29.99 303.30,505.25,29.99"/>
        <lane id=":loop_w.147_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,501.75,29.99 303.30,501.75,29.99"/>
    </edge>
    <edge id=":loop_w.147_2" function="internal">
        <lane id=":loop_w.147_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,494.75,29.99 303.30,494.75,29.99"/>
        <lane id=":loop_w.147_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="303.30,498.25,29.99 303.30,498.25,29.99"/>
    </edge>
    <edge id=":loop_w.196_0" function="internal">
        <lane id=":loop_w.196_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,505.25,33.05 254.46,505.25,33.05"/>
        <lane id=":loop_w.196_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,501.75,33.05 254.46,501.75,33.05"/>
    </edge>
    <edge id=":loop_w.196_2" function="internal">
        <lane id=":loop_w.196_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,494.75,33.05 254.46,494.75,33.05"/>
        <lane id=":loop_w.196_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="254.46,498.25,33.05 254.46,498.25,33.05"/>
    </edge>
    <edge id=":loop_w.245_0" function="internal">
        <lane id=":loop_w.245_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,505.25,36.29 205.64,505.25,36.29"/>
        <lane id=":loop_w.245_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,501.75,36.29 205.64,501.75,36.29"/>
    </edge>
    <edge id=":loop_w.245_2" function="internal">
        <lane id=":loop_w.245_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,494.75,36.29 205.64,494.75,36.29"/>
        <lane id=":loop_w.245_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="205.64,498.25,36.29 205.64,498.25,36.29"/>
    </edge>
    <edge id=":loop_w.294_0" function="internal">
        <lane id=":loop_w.294_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,505.25,39.41 156.80,505.25,39.41"/>
        <lane id=":loop_w.294_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,501.75,39.41 156.80,501.75,39.41"/>
    </edge>
    <edge id=":loop_w.294_2" function="internal">
        <lane id=":loop_w.294_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,494.75,39.41 156.80,494.75,39.41"/>
        <lane id=":loop_w.294_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,498.25,39.41 156.80,498.25,39.41"/>
    </edge>
    <edge id=":loop_w.343_0" function="internal">
        <lane id=":loop_w.343_0_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="107.20,499.23,42.06 106.86,499.13,42.08"/>
        <lane id=":loop_w.343_0_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="108.16,495.86,42.06 107.85,495.78,42.08"/>
    </edge>
    <edge id=":loop_w.343_2" function="internal">
        <lane id=":loop_w.343_2_0" index="0" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="109.84,489.06,42.08 110.06,489.13,42.06"/>
        <lane id=":loop_w.343_2_1" index="1" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="108.85,492.42,42.08 109.11,492.50,42.06"/>
    </edge>
    <edge id=":loop_w.391_0" function="internal">
        <lane id=":loop_w.391_0_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="61.69,477.68,43.88 61.37,477.46,43.88"/>
        <lane id=":loop_w.391_0_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="63.65,474.79,43.88 63.39,474.61,43.88"/>
    </edge>
    <edge id=":loop_w.391_2" function="internal">
        <lane id=":loop_w.391_2_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="67.44,468.89,43.88 67.59,469.00,43.88"/>
        <lane id=":loop_w.391_2_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="65.42,471.75,43.88 65.62,471.89,43.88"/>
    </edge>
    <edge id=":loop_w.440_0" function="internal">
        <lane id=":loop_w.440_0_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="25.43,442.65,44.75 25.21,442.35,44.75"/>
        <lane id=":loop_w.440_0_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="28.22,440.54,44.75 28.03,440.29,44.75"/>
    </edge>
    <edge id=":loop_w.440_2" function="internal">
        <lane id=":loop_w.440_2_0" index="0" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="33.68,436.15,44.75 33.81,436.32,44.75"/>
        <lane id=":loop_w.440_2_1" index="1" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="30.86,438.22,44.75 31.01,438.43,44.75"/>
    </edge>
    <edge id=":loop_w.489_0" function="internal">
        <lane id=":loop_w.489_0_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="2.31,397.84,44.98 2.20,397.48,44.98"/>
        <lane id=":loop_w.489_0_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="5.63,396.74,44.98 5.54,396.44,44.98"/>
    </edge>
    <edge id=":loop_w.489_2" function="internal">
        <lane id=":loop_w.489_2_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="12.22,394.35,44.98 12.28,394.53,44.98"/>
        <lane id=":loop_w.489_2_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="8.88,395.39,44.98 8.96,395.63,44.98"/>
    </edge>
    <edge id=":loop_w.49_0" function="internal">
        <lane id=":loop_w.49_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,505.25,25.66 401.07,505.25,25.66"/>
        <lane id=":loop_w.49_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,501.75,25.66 401.07,501.75,25.66"/>
    </edge>
    <edge id=":loop_w.49_2" function="internal">
        <lane id=":loop_w.49_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,494.75,25.66 401.07,494.75,25.66"/>
        <lane id=":loop_w.49_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="401.07,498.25,25.66 401.07,498.25,25.66"/>
    </edge>
    <edge id=":loop_w.538_0" function="internal">
        <lane id=":loop_w.538_0_0" index="0" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="-5.25,348.03,45.00 -5.25,347.72,45.00"/>
        <lane id=":loop_w.538_0_1" index="1" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="-1.75,348.02,45.00 -1.75,347.72,45.00"/>
    </edge>
    <edge id=":loop_w.538_2" function="internal">
        <lane id=":loop_w.538_2_0" index="0" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="5.25,347.72,45.00 5.25,348.01,45.00"/>
        <lane id=":loop_w.538_2_1" index="1" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="1.75,347.72,45.00 1.75,348.02,45.00"/>
    </edge>
    <edge id=":loop_w.587_0" function="internal">
        <lane id=":loop_w.587_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="-5.25,298.93,45.00 -5.25,298.93,45.00"/>
        <lane id=":loop_w.587_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="-1.75,298.93,45.00 -1.75,298.93,45.00"/>
    </edge>
    <edge id=":loop_w.587_2" function="internal">
        <lane id=":loop_w.587_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="5.25,298.93,45.00 5.25,298.93,45.00"/>
        <lane id=":loop_w.587_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="1.75,298.93,45.00 1.75,298.93,45.00"/>
    </edge>
    <edge id=":loop_w.636_0" function="internal">
        <lane id=":loop_w.636_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="-5.25,250.00,45.00 -5.25,250.00,45.00"/>
        <lane id=":loop_w.636_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="-1.75,250.00,45.00 -1.75,250.00,45.00"/>
    </edge>
    <edge id=":loop_w.636_2" function="internal">
        <lane id=":loop_w.636_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="5.25,250.00,45.00 5.25,250.00,45.00"/>
        <lane id=":loop_w.636_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="1.75,250.00,45.00 1.75,250.00,45.00"/>
    </edge>
    <edge id=":loop_w.685_0" function="internal">
        <lane id=":loop_w.685_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="-5.25,201.07,45.00 -5.25,201.07,45.00"/>
        <lane id=":loop_w.685_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="-1.75,201.07,45.00 -1.75,201.07,45.00"/>
    </edge>
    <edge id=":loop_w.685_2" function="internal">
        <lane id=":loop_w.685_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="5.25,201.07,45.00 5.25,201.07,45.00"/>
        <lane id=":loop_w.685_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="1.75,201.07,45.00 1.75,201.07,45.00"/>
    </edge>
    <edge id=":loop_w.734_0" function="internal">
        <lane id=":loop_w.734_0_0" index="0" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="-5.25,152.28,45.00 -5.25,151.97,45.00"/>
        <lane id=":loop_w.734_0_1" index="1" allow="passenger" speed="22.22" length="0.31" width="3.50" shape="-1.75,152.28,45.00 -1.75,151.98,45.00"/>
    </edge>
    <edge id=":loop_w.734_2" function="internal">
        <lane id=":loop_w.734_2_0" index="0" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="5.25,151.99,45.00 5.25,152.28,45.00"/>
        <lane id=":loop_w.734_2_1" index="1" allow="passenger" speed="22.22" length="0.29" width="3.50" shape="1.75,151.98,45.00 1.75,152.28,45.00"/>
    </edge>
    <edge id=":loop_w.783_0" function="internal">
        <lane id=":loop_w.783_0_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="12.28,105.47,44.98 12.22,105.65,44.98"/>
        <lane id=":loop_w.783_0_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="8.96,104.37,44.98 8.88,104.61,44.98"/>
    </edge>
    <edge id=":loop_w.783_2" function="internal">
        <lane id=":loop_w.783_2_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="2.20,102.52,44.98 2.31,102.16,44.98"/>
        <lane id=":loop_w.783_2_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="5.54,103.56,44.98 5.63,103.26,44.98"/>
    </edge>
    <edge id=":loop_w.832_0" function="internal">
        <lane id=":loop_w.832_0_0" index="0" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="33.81,63.68,44.75 33.68,63.85,44.75"/>
        <lane id=":loop_w.832_0_1" index="1" allow="passenger" speed="22.22" length="0.24" width="3.50" shape="31.01,61.57,44.75 30.86,61.78,44.75"/>
    </edge>
    <edge id=":loop_w.832_2" function="internal">
        <lane id=":loop_w.832_2_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="25.21,57.65,44.75 25.43,57.35,44.75"/>
        <lane id=":loop_w.832_2_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="28.03,59.71,44.75 28.22,59.46,44.75"/>
    </edge>
    <edge id=":loop_w.881_0" function="internal">
        <lane id=":loop_w.881_0_0" index="0" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="67.59,31.00,43.88 67.44,31.11,43.88"/>
        <lane id=":loop_w.881_0_1" index="1" allow="passenger" speed="22.22" length="0.22" width="3.50" shape="65.62,28.11,43.88 65.42,28.25,43.88"/>
    </edge>
    <edge id=":loop_w.881_2" function="internal">
        <lane id=":loop_w.881_2_0" index="0" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="61.37,22.54,43.88 61.69,22.32,43.88"/>
        <lane id=":loop_w.881_2_1" index="1" allow="passenger" speed="22.22" length="0.35" width="3.50" shape="63.39,25.39,43.88 63.65,25.21,43.88"/>
    </edge>
    <edge id=":loop_w.930_0" function="internal">
        <lane id=":loop_w.930_0_0" index="0" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="110.06,10.87,42.06 109.84,10.94,42.08"/>
        <lane id=":loop_w.930_0_1" index="1" allow="passenger" speed="22.22" length="0.25" width="3.50" shape="109.11,7.50,42.06 108.85,7.58,42.08"/>
    </edge>
    <edge id=":loop_w.930_2" function="internal">
        <lane id=":loop_w.930_2_0" index="0" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="106.86,0.87,42.08 107.20,0.77,42.06"/>
        <lane id=":loop_w.930_2_1" index="1" allow="passenger" speed="22.22" length="0.34" width="3.50" shape="107.85,4.22,42.08 108.16,4.14,42.06"/>
    </edge>
    <edge id=":loop_w.979_0" function="internal">
        <lane id=":loop_w.979_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,5.25,39.41 156.80,5.25,39.41"/>
        <lane id=":loop_w.979_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,1.75,39.41 156.80,1.75,39.41"/>
    </edge>
    <edge id=":loop_w.979_2" function="internal">
        <lane id=":loop_w.979_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,-5.25,39.41 156.80,-5.25,39.41"/>
        <lane id=":loop_w.979_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="156.80,-1.75,39.41 156.80,-1.75,39.41"/>
    </edge>
    <edge id=":loop_w.98_0" function="internal">
        <lane id=":loop_w.98_0_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,505.25,27.43 352.17,505.25,27.43"/>
        <lane id=":loop_w.98_0_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,501.75,27.43 352.17,501.75,27.43"/>
    </edge>
    <edge id=":loop_w.98_2" function="internal">
        <lane id=":loop_w.98_2_0" index="0" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,494.75,27.43 352.17,494.75,27.43"/>
        <lane id=":loop_w.98_2_1" index="1" allow="passenger" speed="22.22" length="0.10" width="3.50" shape="352.17,498.25,27.43 352.17,498.25,27.43"/>
    </edge>
    <edge id=":ramp_n.100_0" function="internal">
        <lane id=":ramp_n.100_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="448.25,450.00,25.00 448.25,450.00,25.00"/>
    </edge>
    <edge id=":ramp_n.100_1" function="internal">
        <lane id=":ramp_n.100_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="451.75,450.00,25.00 451.75,450.00,25.00"/>
    </edge>
    <edge id=":ramp_n.50_0" function="internal">
        <lane id=":ramp_n.50_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="448.25,400.00,25.00 448.25,400.00,25.00"/>
    </edge>
    <edge id=":ramp_n.50_1" function="internal">
        <lane id=":ramp_n.50_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="451.75,400.00,25.00 451.75,400.00,25.00"/>
    </edge>
    <edge id=":ramp_s.100_0" function="internal">
        <lane id=":ramp_s.100_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="448.25,100.00,25.00 448.25,100.00,25.00"/>
    </edge>
    <edge id=":ramp_s.100_1" function="internal">
        <lane id=":ramp_s.100_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="451.75,100.00,25.00 451.75,100.00,25.00"/>
    </edge>
    <edge id=":ramp_s.50_0" function="internal">
        <lane id=":ramp_s.50_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="448.25,50.00,25.00 448.25,50.00,25.00"/>
    </edge>
    <edge id=":ramp_s.50_1" function="internal">
        <lane id=":ramp_s.50_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="451.75,50.00,25.00 451.75,50.00,25.00"/>
    </edge>
    <edge id=":town_e.147_0" function="internal">
        <lane id=":town_e.147_0_0" index="0" allow="passenger" speed="13.89" length="3.01" width="3.50" shape="595.75,154.08,25.00 595.14,153.46,25.00 594.61,153.15,25.00 594.03,152.90,25.00 593.25,152.47,25.00"/>
    </edge>
    <edge id=":town_e.147_1" function="internal">
        <lane id=":town_e.147_1_0" index="0" allow="passenger" speed="13.89" length="2.97" width="3.50" shape="595.49,149.75,25.00 596.23,150.22,25.00 596.76,150.53,25.00 597.26,150.86,25.00 597.96,151.40,25.00"/>
    </edge>
    <edge id=":town_e.197_0" function="internal">
        <lane id=":town_e.197_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="598.25,200.86,25.00 598.25,200.86,25.00"/>
    </edge>
    <edge id=":town_e.197_1" function="internal">
        <lane id=":town_e.197_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="601.75,200.86,25.00 601.75,200.86,25.00"/>
    </edge>
    <edge id=":town_e.246_0" function="internal">
        <lane id=":town_e.246_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="598.25,250.00,25.00 598.25,250.00,25.00"/>
    </edge>
    <edge id=":town_e.246_1" function="internal">
        <lane id=":town_e.246_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="601.75,250.00,25.00 601.75,250.00,25.00"/>
    </edge>
    <edge id=":town_e.295_0" function="internal">
        <lane id=":town_e.295_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="598.25,299.14,25.00 598.25,299.14,25.00"/>
    </edge>
    <edge id=":town_e.295_1" function="internal">
        <lane id=":town_e.295_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="601.75,299.14,25.00 601.75,299.14,25.00"/>
    </edge>
    <edge id=":town_e.344_0" function="internal">
        <lane id=":town_e.344_0_0" index="0" allow="passenger" speed="13.89" length="3.95" width="3.50" shape="598.51,347.98,25.00 597.70,348.82,25.00 597.07,349.30,25.00 596.37,349.71,25.00 595.37,350.33,25.00"/>
    </edge>
    <edge id=":town_e.344_1" function="internal">
        <lane id=":town_e.344_1_0" index="0" allow="passenger" speed="8.40" length="3.36" width="3.50" shape="593.14,347.60,25.00 594.06,347.28,25.00 594.66,346.94,25.00 595.17,346.47,25.00 595.83,345.73,25.00"/>
    </edge>
    <edge id=":town_e.393_0" function="internal">
        <lane id=":town_e.393_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="548.27,351.75,25.00 548.27,351.75,25.00"/>
    </edge>
    <edge id=":town_e.393_1" function="internal">
        <lane id=":town_e.393_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="548.27,348.25,25.00 548.27,348.25,25.00"/>
    </edge>
    <edge id=":town_e.442_0" function="internal">
        <lane id=":town_e.442_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="499.14,351.75,25.00 499.14,351.75,25.00"/>
    </edge>
    <edge id=":town_e.442_1" function="internal">
        <lane id=":town_e.442_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="499.14,348.25,25.00 499.14,348.25,25.00"/>
    </edge>
    <edge id=":town_e.49_0" function="internal">
        <lane id=":town_e.49_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="499.14,151.75,25.00 499.14,151.75,25.00"/>
    </edge>
    <edge id=":town_e.49_1" function="internal">
        <lane id=":town_e.49_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="499.14,148.25,25.00 499.14,148.25,25.00"/>
    </edge>
    <edge id=":town_e.98_0" function="internal">
        <lane id=":town_e.98_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="548.27,151.75,25.00 548.27,151.75,25.00"/>
    </edge>
    <edge id=":town_e.98_1" function="internal">
        <lane id=":town_e.98_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="548.27,148.25,25.00 548.27,148.25,25.00"/>
    </edge>
    <edge id=":town_w.147_0" function="internal">
        <lane id=":town_w.147_0_0" index="0" allow="passenger" speed="8.43" length="3.35" width="3.50" shape="306.86,152.40,25.00 305.94,152.72,25.00 305.34,153.06,25.00 304.83,153.53,25.00 304.18,154.27,25.00"/>
    </edge>
    <edge id=":town_w.147_1" function="internal">
        <lane id=":town_w.147_1_0" index="0" allow="passenger" speed="13.89" length="3.92" width="3.50" shape="301.51,152.00,25.00 302.31,151.17,25.00 302.94,150.69,25.00 303.64,150.28,25.00 304.63,149.67,25.00"/>
    </edge>
    <edge id=":town_w.197_0" function="internal">
        <lane id=":town_w.197_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="298.25,200.86,25.00 298.25,200.86,25.00"/>
    </edge>
    <edge id=":town_w.197_1" function="internal">
        <lane id=":town_w.197_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="301.75,200.86,25.00 301.75,200.86,25.00"/>
    </edge>
    <edge id=":town_w.246_0" function="internal">
        <lane id=":town_w.246_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="298.25,250.00,25.00 298.25,250.00,25.00"/>
    </edge>
    <edge id=":town_w.246_1" function="internal">
        <lane id=":town_w.246_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="301.75,250.00,25.00 301.75,250.00,25.00"/>
    </edge>
    <edge id=":town_w.295_0" function="internal">
        <lane id=":town_w.295_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="298.25,299.14,25.00 298.25,299.14,25.00"/>
    </edge>
    <edge id=":town_w.295_1" function="internal">
        <lane id=":town_w.295_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="301.75,299.14,25.00 301.75,299.14,25.00"/>
    </edge>
    <edge id=":town_w.344_0" function="internal">
        <lane id=":town_w.344_0_0" index="0" allow="passenger" speed="13.89" length="2.97" width="3.50" shape="304.52,350.25,25.00 303.77,349.79,25.00 303.25,349.48,25.00 302.75,349.15,25.00 302.05,348.61,25.00"/>
    </edge>
    <edge id=":town_w.344_1" function="internal">
        <lane id=":town_w.344_1_0" index="0" allow="passenger" speed="13.89" length="3.01" width="3.50" shape="304.26,345.92,25.00 304.88,346.54,25.00 305.40,346.85,25.00 305.98,347.10,25.00 306.76,347.53,25.00"/>
    </edge>
    <edge id=":town_w.393_0" function="internal">
        <lane id=":town_w.393_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="351.73,351.75,25.00 351.73,351.75,25.00"/>
    </edge>
    <edge id=":town_w.393_1" function="internal">
        <lane id=":town_w.393_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="351.73,348.25,25.00 351.73,348.25,25.00"/>
    </edge>
    <edge id=":town_w.442_0" function="internal">
        <lane id=":town_w.442_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="400.86,351.75,25.00 400.86,351.75,25.00"/>
    </edge>
    <edge id=":town_w.442_1" function="internal">
        <lane id=":town_w.442_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="400.86,348.25,25.00 400.86,348.25,25.00"/>
    </edge>
    <edge id=":town_w.49_0" function="internal">
        <lane id=":town_w.49_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="400.86,151.75,25.00 400.86,151.75,25.00"/>
    </edge>
    <edge id=":town_w.49_1" function="internal">
        <lane id=":town_w.49_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="400.86,148.25,25.00 400.86,148.25,25.00"/>
    </edge>
    <edge id=":town_w.98_0" function="internal">
        <lane id=":town_w.98_0_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="351.73,151.75,25.00 351.73,151.75,25.00"/>
    </edge>
    <edge id=":town_w.98_1" function="internal">
        <lane id=":town_w.98_1_0" index="0" allow="passenger" speed="13.89" length="0.10" width="3.50" shape="351.73,148.25,25.00 351.73,148.25,25.00"/>
    </edge>

    <edge id="-loop_e" from="N" to="loop_e.1223" priority="10" shape="450.00,500.00,25.00 465.00,500.00,24.94 475.00,500.00,24.82 485.00,500.00,24.66 490.00,500.00,24.55 498.93,500.00,24.34">
        <lane id="-loop_e_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="461.50,494.75,24.95 465.00,494.75,24.94 475.00,494.75,24.82 485.00,494.75,24.66 490.00,494.75,24.55 498.93,494.75,24.34"/>
        <lane id="-loop_e_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="461.50,498.25,24.95 465.00,498.25,24.94 475.00,498.25,24.82 485.00,498.25,24.66 490.00,498.25,24.55 498.93,498.25,24.34"/>
    </edge>
    <edge id="-loop_e.1028" from="loop_e.245" to="loop_e.196" priority="10">
        <lane id="-loop_e.1028_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="694.36,5.25,13.71 645.54,5.25,16.95"/>
        <lane id="-loop_e.1028_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="694.36,1.75,13.71 645.54,1.75,16.95"/>
    </edge>
    <edge id="-loop_e.1077" from="loop_e.196" to="loop_e.147" priority="10" shape="645.54,0.00,16.95 620.00,0.00,18.59 610.00,0.00,19.21 596.70,0.00,20.01">
        <lane id="-loop_e.1077_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="645.54,5.25,16.95 620.00,5.25,18.59 610.00,5.25,19.21 596.70,5.25,20.01"/>
        <lane id="-loop_e.1077_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="645.54,1.75,16.95 620.00,1.75,18.59 610.00,1.75,19.21 596.70,1.75,20.01"/>
    </edge>
    <edge id="-loop_e.1125" from="loop_e.147" to="loop_e.98" priority="10" shape="596.70,0.00,20.01 585.00,0.00,20.68 570.00,0.00,21.49 560.00,0.00,22.00 547.83,0.00,22.57">
        <lane id="-loop_e.1125_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,5.25,20.01 585.00,5.25,20.68 570.00,5.25,21.49 560.00,5.25,22.00 547.83,5.25,22.57"/>
        <lane id="-loop_e.1125_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,1.75,20.01 585.00,1.75,20.68 570.00,1.75,21.49 560.00,1.75,22.00 547.83,1.75,22.57"/>
    </edge>
    <edge id="-loop_e.1174" from="loop_e.98" to="loop_e.49" priority="10" shape="547.83,0.00,22.57 535.00,0.00,23.13 525.00,0.00,23.52 515.00,0.00,23.87 510.00,0.00,24.03 498.93,0.00,24.34">
        <lane id="-loop_e.1174_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="547.83,5.25,22.57 535.00,5.25,23.13 525.00,5.25,23.52 515.00,5.25,23.87 510.00,5.25,24.03 498.93,5.25,24.34"/>
        <lane id="-loop_e.1174_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="547.83,1.75,22.57 535.00,1.75,23.13 525.00,1.75,23.52 515.00,1.75,23.87 510.00,1.75,24.03 498.93,1.75,24.34"/>
    </edge>
    <edge id="-loop_e.1223" from="loop_e.49" to="S" priority="10" shape="498.93,0.00,24.34 490.00,0.00,24.55 485.00,0.00,24.66 475.00,0.00,24.82 465.00,0.00,24.94 450.00,0.00,25.00">
        <lane id="-loop_e.1223_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="498.93,5.25,24.34 490.00,5.25,24.55 485.00,5.25,24.66 475.00,5.25,24.82 465.00,5.25,24.94 461.50,5.25,24.95"/>
        <lane id="-loop_e.1223_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="498.93,1.75,24.34 490.00,1.75,24.55 485.00,1.75,24.66 475.00,1.75,24.82 465.00,1.75,24.94 461.50,1.75,24.95"/>
    </edge>
    <edge id="-loop_e.147" from="loop_e.1125" to="loop_e.1077" priority="10" shape="596.70,500.00,20.01 610.00,500.00,19.21 620.00,500.00,18.59 645.54,500.00,16.95">
        <lane id="-loop_e.147_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,494.75,20.01 610.00,494.75,19.21 620.00,494.75,18.59 645.54,494.75,16.95"/>
        <lane id="-loop_e.147_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,498.25,20.01 610.00,498.25,19.21 620.00,498.25,18.59 645.54,498.25,16.95"/>
    </edge>
    <edge id="-loop_e.196" from="loop_e.1077" to="loop_e.1028" priority="10">
        <lane id="-loop_e.196_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="645.54,494.75,16.95 694.36,494.75,13.71"/>
        <lane id="-loop_e.196_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="645.54,498.25,16.95 694.36,498.25,13.71"/>
    </edge>
    <edge id="-loop_e.245" from="loop_e.1028" to="loop_e.979" priority="10" shape="694.36,500.00,13.71 720.00,500.00,12.04 743.20,500.00,10.59">
        <lane id="-loop_e.245_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="694.36,494.75,13.71 720.00,494.75,12.04 743.20,494.75,10.59"/>
        <lane id="-loop_e.245_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="694.36,498.25,13.71 720.00,498.25,12.04 743.20,498.25,10.59"/>
    </edge>
    <edge id="-loop_e.294" from="loop_e.979" to="loop_e.930" priority="10" shape="743.20,500.00,10.59 750.00,500.00,10.18 752.00,499.99,10.07 753.99,499.95,9.95 755.99,499.88,9.83 757.98,499.79,9.72 759.98,499.67,9.60 761.97,499.52,9.49 763.96,499.35,9.38 765.94,499.15,9.27 767.93,498.92,9.16 769.91,498.67,9.05 771.89,498.40,8.94 773.86,498.09,8.83 775.83,497.76,8.73 777.79,497.40,8.62 779.75,497.02,8.52 781.71,496.61,8.42 783.66,496.17,8.32 785.60,495.71,8.22 787.54,495.23,8.12 789.46,494.72,8.03 791.51,494.14,7.93">
        <lane id="-loop_e.294_0" index="0" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="743.20,494.75,10.59 749.99,494.75,10.18 751.93,494.74,10.07 753.85,494.70,9.95 755.78,494.63,9.83 757.70,494.55,9.72 759.63,494.43,9.60 761.55,494.29,9.49 763.47,494.12,9.38 765.37,493.93,9.27 767.30,493.71,9.16 769.23,493.46,9.05 771.13,493.21,8.94 773.02,492.91,8.83 774.92,492.59,8.73 776.82,492.24,8.62 778.71,491.87,8.52 780.59,491.48,8.42 782.48,491.06,8.32 784.36,490.61,8.22 786.24,490.14,8.12 788.07,489.66,8.03 789.94,489.13,7.94"/>
        <lane id="-loop_e.294_1" index="1" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="743.20,498.25,10.59 750.00,498.25,10.18 751.98,498.24,10.07 753.94,498.20,9.95 755.92,498.13,9.83 757.89,498.04,9.72 759.86,497.92,9.60 761.83,497.78,9.49 763.80,497.61,9.38 765.75,497.41,9.27 767.72,497.18,9.16 769.68,496.93,9.05 771.64,496.67,8.94 773.58,496.36,8.83 775.53,496.04,8.73 777.47,495.68,8.62 779.40,495.30,8.52 781.34,494.90,8.42 783.27,494.47,8.32 785.19,494.01,8.22 787.11,493.53,8.12 789.00,493.03,8.03 790.89,492.50,7.94"/>
    </edge>
    <edge id="-loop_e.343" from="loop_e.930" to="loop_e.881" priority="10" shape="791.51,494.14,7.93 793.30,493.61,7.84 795.21,493.02,7.75 797.11,492.41,7.66 799.00,491.77,7.57 800.89,491.10,7.48 802.76,490.42,7.40 804.62,489.70,7.31 806.48,488.96,7.23 808.32,488.20,7.15 810.16,487.41,7.07 811.98,486.60,7.00 813.80,485.76,6.92 815.60,484.90,6.85 817.39,484.01,6.78 819.16,483.10,6.70 820.93,482.17,6.64 822.68,481.21,6.57 824.42,480.23,6.50 826.15,479.23,6.44 827.86,478.21,6.38 829.56,477.16,6.32 831.25,476.09,6.26 832.92,475.00,6.20 835.48,473.26,6.12">
        <lane id="-loop_e.343_0" index="0" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="790.16,489.06,7.92 791.78,488.59,7.84 793.63,488.01,7.75 795.47,487.42,7.66 797.28,486.81,7.57 799.12,486.16,7.48 800.92,485.50,7.40 802.70,484.81,7.31 804.51,484.09,7.23 806.28,483.36,7.15 808.06,482.60,7.07 809.81,481.82,7.00 811.57,481.01,6.92 813.30,480.18,6.85 815.02,479.32,6.78 816.74,478.44,6.70 818.45,477.54,6.64 820.13,476.62,6.57 821.82,475.67,6.50 823.49,474.70,6.44 825.14,473.72,6.38 826.78,472.71,6.32 828.41,471.67,6.26 830.00,470.64,6.20 832.41,469.00,6.12"/>
        <lane id="-loop_e.343_1" index="1" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="791.15,492.42,7.92 792.79,491.94,7.84 794.68,491.35,7.75 796.56,490.75,7.66 798.43,490.12,7.57 800.30,489.45,7.48 802.15,488.78,7.40 803.98,488.07,7.31 805.82,487.34,7.23 807.64,486.59,7.15 809.46,485.81,7.07 811.26,485.01,7.00 813.06,484.18,6.92 814.83,483.33,6.85 816.60,482.45,6.78 818.35,481.55,6.70 820.10,480.63,6.64 821.83,479.68,6.57 823.55,478.71,6.50 825.26,477.72,6.44 826.95,476.71,6.38 828.63,475.68,6.32 830.30,474.62,6.26 831.95,473.55,6.20 834.38,471.89,6.12"/>
    </edge>
    <edge id="-loop_e.391" from="loop_e.881" to="loop_e.832" priority="10" shape="835.48,473.26,6.12 837.84,471.59,6.04 839.46,470.41,5.99 841.05,469.20,5.94 842.63,467.98,5.89 844.19,466.74,5.85 845.74,465.48,5.80 847.26,464.19,5.76 848.78,462.89,5.72 850.27,461.56,5.68 851.75,460.22,5.64 853.20,458.85,5.60 854.64,457.47,5.57 856.07,456.07,5.54 857.47,454.64,5.50 858.85,453.20,5.47 860.22,451.75,5.44 861.56,450.27,5.41 862.89,448.78,5.39 864.19,447.26,5.36 865.47,445.74,5.34 866.74,444.19,5.31 867.98,442.63,5.29 869.20,441.05,5.27 870.47,439.37,5.25">
        <lane id="-loop_e.391_0" index="0" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="832.56,468.89,6.12 834.78,467.32,6.04 836.32,466.20,5.99 837.86,465.03,5.94 839.39,463.85,5.89 840.90,462.65,5.85 842.39,461.44,5.80 843.86,460.19,5.76 845.33,458.94,5.72 846.76,457.66,5.68 848.19,456.37,5.64 849.58,455.05,5.60 850.99,453.70,5.57 852.36,452.36,5.54 853.70,450.99,5.50 855.05,449.58,5.47 856.37,448.19,5.44 857.66,446.76,5.41 858.94,445.33,5.39 860.19,443.86,5.36 861.43,442.39,5.34 862.65,440.89,5.31 863.85,439.39,5.29 865.03,437.86,5.27 866.19,436.32,5.25"/>
        <lane id="-loop_e.391_1" index="1" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="834.58,471.75,6.12 836.82,470.17,6.04 838.41,469.01,5.99 839.99,467.81,5.94 841.55,466.60,5.89 843.09,465.38,5.85 844.62,464.13,5.80 846.13,462.86,5.76 847.63,461.57,5.72 849.10,460.26,5.68 850.56,458.94,5.64 851.99,457.58,5.60 853.42,456.21,5.57 854.83,454.83,5.54 856.21,453.42,5.50 857.58,451.99,5.47 858.94,450.56,5.44 860.26,449.10,5.41 861.57,447.63,5.39 862.86,446.13,5.36 864.12,444.62,5.34 865.38,443.09,5.31 866.60,441.55,5.29 867.81,439.99,5.27 868.99,438.43,5.25"/>
    </edge>
    <edge id="-loop_e.440" from="loop_e.832" to="loop_e.783" priority="10" shape="870.47,439.37,5.25 871.59,437.84,5.23 872.74,436.22,5.21 873.88,434.58,5.19 875.00,432.92,5.18 876.09,431.25,5.16 877.16,429.56,5.15 878.21,427.86,5.14 879.23,426.15,5.12 880.24,424.42,5.11 881.21,422.68,5.10 882.17,420.93,5.09 883.10,419.16,5.08 884.01,417.39,5.07 884.90,415.60,5.07 885.76,413.79,5.06 886.59,411.98,5.05 887.41,410.16,5.05 888.20,408.32,5.04 888.96,406.48,5.04 889.70,404.62,5.03 890.42,402.76,5.03 891.10,400.89,5.02 891.77,399.00,5.02 892.75,396.05,5.01">
        <lane id="-loop_e.440_0" index="0" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="866.32,436.15,5.25 867.33,434.77,5.23 868.44,433.20,5.21 869.55,431.61,5.19 870.63,430.02,5.18 871.67,428.41,5.16 872.71,426.78,5.15 873.72,425.14,5.14 874.71,423.48,5.12 875.68,421.82,5.11 876.62,420.14,5.10 877.54,418.45,5.09 878.44,416.74,5.08 879.32,415.02,5.07 880.18,413.30,5.07 881.00,411.57,5.06 881.81,409.81,5.05 882.60,408.05,5.05 883.36,406.28,5.04 884.09,404.51,5.04 884.81,402.70,5.03 885.50,400.92,5.03 886.16,399.12,5.02 886.80,397.31,5.02 887.72,394.53,5.01"/>
        <lane id="-loop_e.440_1" index="1" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="869.14,438.22,5.25 870.17,436.82,5.23 871.31,435.21,5.21 872.44,433.59,5.19 873.54,431.95,5.18 874.62,430.30,5.16 875.68,428.63,5.15 876.71,426.95,5.14 877.72,425.26,5.12 878.72,423.55,5.11 879.68,421.83,5.10 880.63,420.10,5.09 881.55,418.35,5.08 882.45,416.60,5.07 883.33,414.83,5.07 884.17,413.05,5.06 885.00,411.26,5.05 885.81,409.46,5.05 886.59,407.64,5.04 887.34,405.82,5.04 888.07,403.98,5.03 888.78,402.15,5.03 889.45,400.30,5.02 890.11,398.44,5.02 891.04,395.63,5.01"/>
    </edge>
    <edge id="-loop_e.489" from="loop_e.783" to="loop_e.734" priority="10" shape="892.75,396.05,5.01 893.61,393.30,5.01 894.18,391.39,5.01 894.71,389.46,5.01 895.23,387.54,5.01 895.71,385.60,5.00 896.18,383.66,5.00 896.61,381.71,5.00 897.02,379.75,5.00 897.40,377.79,5.00 897.76,375.83,5.00 898.09,373.86,5.00 898.40,371.89,5.00 898.67,369.91,5.00 898.92,367.93,5.00 899.15,365.94,5.00 899.35,363.96,5.00 899.52,361.97,5.00 899.67,359.98,5.00 899.79,357.98,5.00 899.88,355.99,5.00 899.95,353.99,5.00 899.99,352.00,5.00 900.00,347.87,5.00">
        <lane id="-loop_e.489_0" index="0" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="887.78,394.35,5.01 888.59,391.76,5.01 889.13,389.94,5.01 889.64,388.08,5.01 890.15,386.22,5.01 890.61,384.35,5.00 891.07,382.48,5.00 891.48,380.61,5.00 891.87,378.71,5.00 892.24,376.82,5.00 892.59,374.92,5.00 892.91,373.02,5.00 893.21,371.13,5.00 893.46,369.23,5.00 893.71,367.30,5.00 893.93,365.37,5.00 894.12,363.47,5.00 894.29,361.55,5.00 894.43,359.63,5.00 894.55,357.70,5.00 894.63,355.78,5.00 894.70,353.85,5.00 894.74,351.96,5.00 894.75,348.01,5.00"/>
        <lane id="-loop_e.489_1" index="1" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="891.12,395.39,5.01 891.94,392.79,5.01 892.50,390.91,5.01 893.02,389.00,5.01 893.54,387.10,5.01 894.01,385.18,5.00 894.48,383.27,5.00 894.90,381.34,5.00 895.30,379.40,5.00 895.68,377.47,5.00 896.04,375.53,5.00 896.36,373.58,5.00 896.67,371.64,5.00 896.93,369.68,5.00 897.18,367.72,5.00 897.41,365.75,5.00 897.61,363.80,5.00 897.78,361.83,5.00 897.92,359.86,5.00 898.04,357.89,5.00 898.13,355.92,5.00 898.20,353.94,5.00 898.24,351.99,5.00 898.25,348.02,5.00"/>
    </edge>
    <edge id="-loop_e.49" from="loop_e.1223" to="loop_e.1174" priority="10" shape="498.93,500.00,24.34 510.00,500.00,24.03 515.00,500.00,23.87 525.00,500.00,23.52 535.00,500.00,23.13 547.83,500.00,22.57">
        <lane id="-loop_e.49_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="498.93,494.75,24.34 510.00,494.75,24.03 515.00,494.75,23.87 525.00,494.75,23.52 535.00,494.75,23.13 547.83,494.75,22.57"/>
        <lane id="-loop_e.49_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="498.93,498.25,24.34 510.00,498.25,24.03 515.00,498.25,23.87 525.00,498.25,23.52 535.00,498.25,23.13 547.83,498.25,22.57"/>
    </edge>
    <edge id="-loop_e.538" from="loop_e.734" to="loop_e.685" priority="10">
        <lane id="-loop_e.538_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="894.75,347.72,5.00 894.75,298.93,5.00"/>
        <lane id="-loop_e.538_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="898.25,347.72,5.00 898.25,298.93,5.00"/>
    </edge>
    <edge id="-loop_e.587" from="loop_e.685" to="loop_e.636" priority="10">
        <lane id="-loop_e.587_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="894.75,298.93,5.00 894.75,250.00,5.00"/>
        <lane id="-loop_e.587_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="898.25,298.93,5.00 898.25,250.00,5.00"/>
    </edge>
    <edge id="-loop_e.636" from="loop_e.636" to="loop_e.587" priority="10">
        <lane id="-loop_e.636_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="894.75,250.00,5.00 894.75,201.07,5.00"/>
        <lane id="-loop_e.636_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="898.25,250.00,5.00 898.25,201.07,5.00"/>
    </edge>
    <edge id="-loop_e.685" from="loop_e.587" to="loop_e.538" priority="10">
        <lane id="-loop_e.685_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="894.75,201.07,5.00 894.75,152.28,5.00"/>
        <lane id="-loop_e.685_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="898.25,201.07,5.00 898.25,152.28,5.00"/>
    </edge>
    <edge id="-loop_e.734" from="loop_e.538" to="loop_e.489" priority="10" shape="900.00,152.13,5.00 899.99,148.00,5.00 899.95,146.01,5.00 899.88,144.01,5.00 899.79,142.02,5.00 899.67,140.02,5.00 899.52,138.03,5.00 899.35,136.04,5.00 899.15,134.06,5.00 898.92,132.07,5.00 898.67,130.09,5.00 898.40,128.11,5.00 898.09,126.14,5.00 897.76,124.17,5.00 897.40,122.21,5.00 897.02,120.25,5.00 896.61,118.29,5.00 896.18,116.34,5.00 895.71,114.40,5.00 895.23,112.46,5.01 894.71,110.54,5.01 894.18,108.61,5.01 893.61,106.70,5.01 892.75,103.95,5.01">
        <lane id="-loop_e.734_0" index="0" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="894.75,151.99,5.00 894.74,148.04,5.00 894.70,146.15,5.00 894.63,144.22,5.00 894.55,142.30,5.00 894.43,140.37,5.00 894.29,138.45,5.00 894.12,136.53,5.00 893.93,134.63,5.00 893.71,132.70,5.00 893.46,130.77,5.00 893.21,128.87,5.00 892.91,126.98,5.00 892.59,125.08,5.00 892.24,123.18,5.00 891.87,121.29,5.00 891.48,119.39,5.00 891.07,117.52,5.00 890.61,115.65,5.00 890.15,113.78,5.01 889.64,111.92,5.01 889.13,110.06,5.01 888.59,108.24,5.01 887.78,105.65,5.01"/>
        <lane id="-loop_e.734_1" index="1" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="898.25,151.98,5.00 898.24,148.01,5.00 898.20,146.06,5.00 898.13,144.08,5.00 898.04,142.11,5.00 897.92,140.14,5.00 897.78,138.17,5.00 897.61,136.20,5.00 897.41,134.25,5.00 897.18,132.28,5.00 896.93,130.32,5.00 896.67,128.36,5.00 896.36,126.42,5.00 896.04,124.47,5.00 895.68,122.53,5.00 895.30,120.60,5.00 894.90,118.66,5.00 894.48,116.73,5.00 894.01,114.82,5.00 893.54,112.90,5.01 893.02,111.00,5.01 892.50,109.09,5.01 891.94,107.21,5.01 891.12,104.61,5.01"/>
    </edge>
    <edge id="-loop_e.783" from="loop_e.489" to="loop_e.440" priority="10" shape="892.75,103.95,5.01 891.77,101.00,5.02 891.10,99.11,5.02 890.42,97.24,5.03 889.70,95.38,5.03 888.96,93.52,5.04 888.20,91.68,5.04 887.41,89.84,5.05 886.59,88.02,5.05 885.76,86.20,5.06 884.90,84.40,5.07 884.01,82.61,5.07 883.10,80.84,5.08 882.17,79.07,5.09 881.21,77.32,5.10 880.24,75.58,5.11 879.23,73.85,5.12 878.21,72.14,5.14 877.16,70.44,5.15 876.09,68.75,5.16 875.00,67.08,5.18 873.88,65.42,5.19 872.74,63.78,5.21 871.59,62.16,5.23 870.47,60.63,5.25">
        <lane id="-loop_e.783_0" index="0" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="887.72,105.47,5.01 886.80,102.69,5.02 886.16,100.88,5.02 885.50,99.08,5.03 884.81,97.30,5.03 884.09,95.49,5.04 883.36,93.72,5.04 882.60,91.95,5.05 881.81,90.19,5.05 881.00,88.42,5.06 880.18,86.70,5.07 879.32,84.98,5.07 878.44,83.26,5.08 877.54,81.55,5.09 876.62,79.86,5.10 875.68,78.18,5.11 874.71,76.52,5.12 873.72,74.86,5.14 872.71,73.22,5.15 871.67,71.59,5.16 870.63,69.98,5.18 869.55,68.39,5.19 868.44,66.80,5.21 867.33,65.23,5.23 866.32,63.85,5.25"/>
        <lane id="-loop_e.783_1" index="1" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="891.04,104.37,5.01 890.11,101.56,5.02 889.45,99.70,5.02 888.78,97.85,5.03 888.07,96.02,5.03 887.34,94.18,5.04 886.59,92.36,5.04 885.81,90.54,5.05 885.00,88.74,5.05 884.17,86.94,5.06 883.33,85.17,5.07 882.45,83.40,5.07 881.55,81.65,5.08 880.63,79.90,5.09 879.68,78.17,5.10 878.72,76.45,5.11 877.72,74.74,5.12 876.71,73.05,5.14 875.68,71.37,5.15 874.62,69.70,5.16 873.54,68.05,5.18 872.44,66.41,5.19 871.31,64.79,5.21 870.17,63.18,5.23 869.14,61.78,5.25"/>
    </edge>
    <edge id="-loop_e.832" from="loop_e.440" to="loop_e.391" priority="10" shape="870.47,60.63,5.25 869.20,58.95,5.27 867.98,57.37,5.29 866.74,55.81,5.31 865.47,54.26,5.34 864.19,52.74,5.36 862.89,51.22,5.39 861.56,49.73,5.41 860.22,48.25,5.44 858.85,46.79,5.47 857.47,45.36,5.50 856.07,43.93,5.54 854.64,42.53,5.57 853.20,41.15,5.60 851.75,39.78,5.64 850.27,38.44,5.68 848.78,37.11,5.72 847.26,35.81,5.76 845.74,34.52,5.80 844.19,33.26,5.85 842.63,32.02,5.89 841.05,30.80,5.94 839.46,29.59,5.99 837.84,28.41,6.04 835.48,26.74,6.12">
        <lane id="-loop_e.832_0" index="0" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="866.19,63.68,5.25 865.03,62.14,5.27 863.85,60.61,5.29 862.65,59.11,5.31 861.43,57.61,5.34 860.19,56.14,5.36 858.94,54.67,5.39 857.66,53.24,5.41 856.36,51.81,5.44 855.05,50.41,5.47 853.71,49.02,5.50 852.36,47.64,5.54 850.99,46.30,5.57 849.58,44.95,5.60 848.19,43.63,5.64 846.76,42.34,5.68 845.33,41.06,5.72 843.86,39.81,5.76 842.39,38.56,5.80 840.90,37.35,5.85 839.39,36.15,5.89 837.86,34.97,5.94 836.32,33.80,5.99 834.78,32.68,6.04 832.56,31.11,6.12"/>
        <lane id="-loop_e.832_1" index="1" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="868.99,61.57,5.25 867.81,60.01,5.27 866.60,58.45,5.29 865.38,56.91,5.31 864.12,55.38,5.34 862.86,53.87,5.36 861.57,52.37,5.39 860.26,50.90,5.41 858.93,49.44,5.44 857.58,48.00,5.47 856.22,46.58,5.50 854.83,45.17,5.54 853.42,43.79,5.57 851.99,42.42,5.60 850.56,41.06,5.64 849.10,39.74,5.68 847.63,38.43,5.72 846.13,37.14,5.76 844.62,35.87,5.80 843.09,34.62,5.85 841.55,33.40,5.89 839.99,32.19,5.94 838.41,30.99,5.99 836.82,29.83,6.04 834.58,28.25,6.12"/>
    </edge>
    <edge id="-loop_e.881" from="loop_e.391" to="loop_e.343" priority="10" shape="835.48,26.74,6.12 832.92,25.00,6.20 831.25,23.91,6.26 829.56,22.84,6.32 827.86,21.79,6.38 826.15,20.77,6.44 824.42,19.76,6.50 822.68,18.79,6.57 820.93,17.83,6.64 819.16,16.90,6.70 817.39,15.99,6.78 815.60,15.10,6.85 813.80,14.24,6.92 811.98,13.40,7.00 810.16,12.59,7.07 808.32,11.80,7.15 806.48,11.04,7.23 804.62,10.30,7.31 802.76,9.58,7.40 800.89,8.90,7.48 799.00,8.23,7.57 797.11,7.59,7.66 795.21,6.98,7.75 793.30,6.39,7.84 791.51,5.86,7.93">
        <lane id="-loop_e.881_0" index="0" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="832.41,31.00,6.12 830.00,29.36,6.20 828.41,28.33,6.26 826.78,27.29,6.32 825.14,26.28,6.38 823.48,25.29,6.44 821.82,24.32,6.50 820.14,23.38,6.57 818.45,22.46,6.64 816.74,21.56,6.70 815.02,20.68,6.78 813.30,19.82,6.85 811.57,18.99,6.92 809.81,18.18,7.00 808.06,17.40,7.07 806.28,16.64,7.15 804.51,15.91,7.23 802.70,15.19,7.31 800.92,14.50,7.40 799.12,13.84,7.48 797.28,13.19,7.57 795.47,12.58,7.66 793.63,11.99,7.75 791.78,11.41,7.84 790.16,10.94,7.92"/>
        <lane id="-loop_e.881_1" index="1" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="834.38,28.11,6.12 831.95,26.45,6.20 830.30,25.38,6.26 828.63,24.32,6.32 826.95,23.29,6.38 825.26,22.28,6.44 823.55,21.28,6.50 821.83,20.32,6.57 820.10,19.37,6.64 818.35,18.45,6.70 816.60,17.55,6.78 814.83,16.67,6.85 813.06,15.82,6.92 811.26,14.99,7.00 809.46,14.19,7.07 807.64,13.41,7.15 805.82,12.66,7.23 803.98,11.93,7.31 802.15,11.22,7.40 800.30,10.55,7.48 798.43,9.88,7.57 796.56,9.25,7.66 794.68,8.65,7.75 792.79,8.06,7.84 791.15,7.58,7.92"/>
    </edge>
    <edge id="-loop_e.930" from="loop_e.343" to="loop_e.294" priority="10" shape="791.51,5.86,7.93 789.46,5.28,8.03 787.54,4.77,8.12 785.60,4.29,8.22 783.66,3.82,8.32 781.71,3.39,8.42 779.75,2.98,8.52 777.79,2.60,8.62 775.83,2.24,8.73 773.86,1.91,8.83 771.89,1.60,8.94 769.91,1.33,9.05 767.93,1.08,9.16 765.94,0.85,9.27 763.96,0.65,9.38 761.97,0.48,9.49 759.98,0.33,9.60 757.98,0.21,9.72 755.99,0.12,9.83 753.99,0.05,9.95 752.00,0.01,10.07 750.00,0.00,10.18 743.20,0.00,10.59">
        <lane id="-loop_e.930_0" index="0" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="789.94,10.87,7.94 788.07,10.34,8.03 786.24,9.86,8.12 784.35,9.39,8.22 782.48,8.93,8.32 780.61,8.52,8.42 778.71,8.13,8.52 776.82,7.76,8.62 774.92,7.41,8.73 773.02,7.09,8.83 771.13,6.79,8.94 769.23,6.54,9.05 767.30,6.29,9.16 765.37,6.07,9.27 763.47,5.88,9.38 761.55,5.71,9.49 759.63,5.57,9.60 757.70,5.45,9.72 755.78,5.37,9.83 753.85,5.30,9.95 751.93,5.26,10.07 749.99,5.25,10.18 743.20,5.25,10.59"/>
        <lane id="-loop_e.930_1" index="1" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="790.89,7.50,7.94 789.00,6.97,8.03 787.11,6.47,8.12 785.18,5.99,8.22 783.27,5.52,8.32 781.34,5.10,8.42 779.40,4.70,8.52 777.47,4.32,8.62 775.53,3.96,8.73 773.58,3.64,8.83 771.64,3.33,8.94 769.68,3.07,9.05 767.72,2.82,9.16 765.75,2.59,9.27 763.80,2.39,9.38 761.83,2.22,9.49 759.86,2.08,9.60 757.89,1.96,9.72 755.92,1.87,9.83 753.94,1.80,9.95 751.98,1.76,10.07 750.00,1.75,10.18 743.20,1.75,10.59"/>
    </edge>
    <edge id="-loop_e.979" from="loop_e.294" to="loop_e.245" priority="10" shape="743.20,0.00,10.59 720.00,0.00,12.04 694.36,0.00,13.71">
        <lane id="-loop_e.979_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="743.20,5.25,10.59 720.00,5.25,12.04 694.36,5.25,13.71"/>
        <lane id="-loop_e.979_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="743.20,1.75,10.59 720.00,1.75,12.04 694.36,1.75,13.71"/>
    </edge>
    <edge id="-loop_e.98" from="loop_e.1174" to="loop_e.1125" priority="10" shape="547.83,500.00,22.57 560.00,500.00,22.00 570.00,500.00,21.49 585.00,500.00,20.68 596.70,500.00,20.01">
        <lane id="-loop_e.98_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="547.83,494.75,22.57 560.00,494.75,22.00 570.00,494.75,21.49 585.00,494.75,20.68 596.70,494.75,20.01"/>
        <lane id="-loop_e.98_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="547.83,498.25,22.57 560.00,498.25,22.00 570.00,498.25,21.49 585.00,498.25,20.68 596.70,498.25,20.01"/>
    </edge>
    <edge id="-loop_w" from="S" to="loop_w.1223" priority="10" shape="450.00,0.00,25.00 435.00,0.00,25.06 425.00,0.00,25.18 415.00,0.00,25.34 410.00,0.00,25.45 401.07,0.00,25.66">
        <lane id="-loop_w_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="438.50,5.25,25.05 435.00,5.25,25.06 425.00,5.25,25.18 415.00,5.25,25.34 410.00,5.25,25.45 401.07,5.25,25.66"/>
        <lane id="-loop_w_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="438.50,1.75,25.05 435.00,1.75,25.06 425.00,1.75,25.18 415.00,1.75,25.34 410.00,1.75,25.45 401.07,1.75,25.66"/>
    </edge>
    <edge id="-loop_w.1028" from="loop_w.245" to="loop_w.196" priority="10">
        <lane id="-loop_w.1028_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="205.64,494.75,36.29 254.46,494.75,33.05"/>
        <lane id="-loop_w.1028_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="205.64,498.25,36.29 254.46,498.25,33.05"/>
    </edge>
    <edge id="-loop_w.1077" from="loop_w.196" to="loop_w.147" priority="10" shape="254.46,500.00,33.05 280.00,500.00,31.41 290.00,500.00,30.79 303.30,500.00,29.99">
        <lane id="-loop_w.1077_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="254.46,494.75,33.05 280.00,494.75,31.41 290.00,494.75,30.79 303.30,494.75,29.99"/>
        <lane id="-loop_w.1077_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="254.46,498.25,33.05 280.00,498.25,31.41 290.00,498.25,30.79 303.30,498.25,29.99"/>
    </edge>
    <edge id="-loop_w.1125" from="loop_w.147" to="loop_w.98" priority="10" shape="303.30,500.00,29.99 315.00,500.00,29.32 330.00,500.00,28.51 340.00,500.00,28.00 352.17,500.00,27.43">
        <lane id="-loop_w.1125_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,494.75,29.99 315.00,494.75,29.32 330.00,494.75,28.51 340.00,494.75,28.00 352.17,494.75,27.43"/>
        <lane id="-loop_w.1125_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,498.25,29.99 315.00,498.25,29.32 330.00,498.25,28.51 340.00,498.25,28.00 352.17,498.25,27.43"/>
    </edge>
    <edge id="-loop_w.1174" from="loop_w.98" to="loop_w.49" priority="10" shape="352.17,500.00,27.43 365.00,500.00,26.87 375.00,500.00,26.48 385.00,500.00,26.13 390.00,500.00,25.97 401.07,500.00,25.66">
        <lane id="-loop_w.1174_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="352.17,494.75,27.43 365.00,494.75,26.87 375.00,494.75,26.48 385.00,494.75,26.13 390.00,494.75,25.97 401.07,494.75,25.66"/>
        <lane id="-loop_w.1174_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="352.17,498.25,27.43 365.00,498.25,26.87 375.00,498.25,26.48 385.00,498.25,26.13 390.00,498.25,25.97 401.07,498.25,25.66"/>
    </edge>
    <edge id="-loop_w.1223" from="loop_w.49" to="N" priority="10" shape="401.07,500.00,25.66 410.00,500.00,25.45 415.00,500.00,25.34 425.00,500.00,25.18 435.00,500.00,25.06 450.00,500.00,25.00">
        <lane id="-loop_w.1223_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="401.07,494.75,25.66 410.00,494.75,25.45 415.00,494.75,25.34 425.00,494.75,25.18 435.00,494.75,25.06 438.50,494.75,25.05"/>
        <lane id="-loop_w.1223_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="401.07,498.25,25.66 410.00,498.25,25.45 415.00,498.25,25.34 425.00,498.25,25.18 435.00,498.25,25.06 438.50,498.25,25.05"/>
    </edge>
    <edge id="-loop_w.147" from="loop_w.1125" to="loop_w.1077" priority="10" shape="303.30,0.00,29.99 290.00,0.00,30.79 280.00,0.00,31.41 254.46,0.00,33.05">
        <lane id="-loop_w.147_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,5.25,29.99 290.00,5.25,30.79 280.00,5.25,31.41 254.46,5.25,33.05"/>
        <lane id="-loop_w.147_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,1.75,29.99 290.00,1.75,30.79 280.00,1.75,31.41 254.46,1.75,33.05"/>
    </edge>
    <edge id="-loop_w.196" from="loop_w.1077" to="loop_w.1028" priority="10">
        <lane id="-loop_w.196_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="254.46,5.25,33.05 205.64,5.25,36.29"/>
        <lane id="-loop_w.196_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="254.46,1.75,33.05 205.64,1.75,36.29"/>
    </edge>
    <edge id="-loop_w.245" from="loop_w.1028" to="loop_w.979" priority="10" shape="205.64,0.00,36.29 180.00,0.00,37.96 156.80,0.00,39.41">
        <lane id="-loop_w.245_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="205.64,5.25,36.29 180.00,5.25,37.96 156.80,5.25,39.41"/>
        <lane id="-loop_w.245_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="205.64,1.75,36.29 180.00,1.75,37.96 156.80,1.75,39.41"/>
    </edge>
    <edge id="-loop_w.294" from="loop_w.979" to="loop_w.930" priority="10" shape="156.80,0.00,39.41 150.00,0.00,39.82 148.00,0.01,39.93 146.01,0.05,40.05 144.01,0.12,40.17 142.02,0.21,40.28 140.02,0.33,40.40 138.03,0.48,40.51 136.04,0.65,40.62 134.06,0.85,40.73 132.07,1.08,40.84 130.09,1.33,40.95 128.11,1.60,41.06 126.14,1.91,41.17 124.17,2.24,41.27 122.21,2.60,41.38 120.25,2.98,41.48 118.29,3.39,41.58 116.34,3.82,41.68 114.40,4.29,41.78 112.46,4.77,41.88 110.54,5.28,41.97 108.49,5.86,42.07">
        <lane id="-loop_w.294_0" index="0" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="156.80,5.25,39.41 150.01,5.25,39.82 148.07,5.26,39.93 146.15,5.30,40.05 144.22,5.37,40.17 142.30,5.45,40.28 140.37,5.57,40.40 138.45,5.71,40.51 136.53,5.88,40.62 134.63,6.07,40.73 132.70,6.29,40.84 130.77,6.54,40.95 128.87,6.79,41.06 126.98,7.09,41.17 125.08,7.41,41.27 123.18,7.76,41.38 121.29,8.13,41.48 119.39,8.52,41.58 117.52,8.93,41.68 115.65,9.39,41.78 113.76,9.86,41.88 111.93,10.34,41.97 110.06,10.87,42.06"/>
        <lane id="-loop_w.294_1" index="1" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="156.80,1.75,39.41 150.00,1.75,39.82 148.02,1.76,39.93 146.06,1.80,40.05 144.08,1.87,40.17 142.11,1.96,40.28 140.14,2.08,40.40 138.17,2.22,40.51 136.20,2.39,40.62 134.25,2.59,40.73 132.28,2.82,40.84 130.32,3.07,40.95 128.36,3.33,41.06 126.42,3.64,41.17 124.47,3.96,41.27 122.53,4.32,41.38 120.60,4.70,41.48 118.66,5.10,41.58 116.73,5.52,41.68 114.82,5.99,41.78 112.89,6.47,41.88 111.00,6.97,41.97 109.11,7.50,42.06"/>
    </edge>
    <edge id="-loop_w.343" from="loop_w.930" to="loop_w.881" priority="10" shape="108.49,5.86,42.07 106.70,6.39,42.16 104.79,6.98,42.25 102.89,7.59,42.34 101.00,8.23,42.43 99.11,8.90,42.52 97.24,9.58,42.60 95.38,10.30,42.69 93.52,11.04,42.77 91.68,11.80,42.85 89.84,12.59,42.93 88.02,13.40,43.00 86.20,14.24,43.08 84.40,15.10,43.15 82.61,15.99,43.22 80.84,16.90,43.30 79.07,17.83,43.36 77.32,18.79,43.43 75.58,19.76,43.50 73.85,20.77,43.56 72.14,21.79,43.62 70.44,22.84,43.68 68.75,23.91,43.74 67.08,25.00,43.80 64.52,26.74,43.88">
        <lane id="-loop_w.343_0" index="0" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="109.84,10.94,42.08 108.22,11.41,42.16 106.37,11.99,42.25 104.53,12.58,42.34 102.72,13.19,42.43 100.88,13.84,42.52 99.08,14.50,42.60 97.30,15.19,42.69 95.49,15.91,42.77 93.72,16.64,42.85 91.94,17.40,42.93 90.19,18.18,43.00 88.43,18.99,43.08 86.70,19.82,43.15 84.98,20.68,43.22 83.26,21.56,43.30 81.55,22.46,43.36 79.86,23.38,43.43 78.18,24.32,43.50 76.52,25.29,43.56 74.86,26.28,43.62 73.22,27.29,43.68 71.59,28.33,43.74 70.00,29.36,43.80 67.59,31.00,43.88"/>
        <lane id="-loop_w.343_1" index="1" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="108.85,7.58,42.08 107.21,8.06,42.16 105.32,8.65,42.25 103.44,9.25,42.34 101.57,9.88,42.43 99.70,10.55,42.52 97.85,11.22,42.60 96.02,11.93,42.69 94.18,12.66,42.77 92.36,13.41,42.85 90.54,14.19,42.93 88.74,14.99,43.00 86.94,15.82,43.08 85.17,16.67,43.15 83.40,17.55,43.22 81.65,18.45,43.30 79.90,19.37,43.36 78.17,20.32,43.43 76.45,21.28,43.50 74.74,22.28,43.56 73.05,23.29,43.62 71.37,24.32,43.68 69.70,25.38,43.74 68.05,26.45,43.80 65.62,28.11,43.88"/>
    </edge>
    <edge id="-loop_w.391" from="loop_w.881" to="loop_w.832" priority="10" shape="64.52,26.74,43.88 62.16,28.41,43.96 60.54,29.59,44.01 58.95,30.80,44.06 57.37,32.02,44.11 55.81,33.26,44.15 54.26,34.52,44.20 52.74,35.81,44.24 51.22,37.11,44.28 49.73,38.44,44.32 48.25,39.78,44.36 46.79,41.15,44.40 45.36,42.53,44.43 43.93,43.93,44.46 42.53,45.36,44.50 41.15,46.79,44.53 39.78,48.25,44.56 38.44,49.73,44.59 37.11,51.22,44.61 35.81,52.74,44.64 34.52,54.26,44.66 33.26,55.81,44.69 32.02,57.37,44.71 30.80,58.95,44.73 29.53,60.63,44.75">
        <lane id="-loop_w.391_0" index="0" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="67.44,31.11,43.88 65.22,32.68,43.96 63.68,33.80,44.01 62.14,34.97,44.06 60.61,36.15,44.11 59.10,37.35,44.15 57.61,38.56,44.20 56.14,39.81,44.24 54.67,41.06,44.28 53.24,42.34,44.32 51.81,43.64,44.36 50.41,44.95,44.40 49.02,46.29,44.43 47.64,47.64,44.46 46.29,49.02,44.50 44.95,50.41,44.53 43.64,51.81,44.56 42.34,53.24,44.59 41.06,54.67,44.61 39.81,56.14,44.64 38.56,57.61,44.66 37.35,59.10,44.69 36.15,60.61,44.71 34.97,62.14,44.73 33.81,63.68,44.75"/>
        <lane id="-loop_w.391_1" index="1" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="65.42,28.25,43.88 63.18,29.83,43.96 61.59,30.99,44.01 60.01,32.19,44.06 58.45,33.40,44.11 56.91,34.62,44.15 55.38,35.87,44.20 53.87,37.14,44.24 52.37,38.43,44.28 50.90,39.74,44.32 49.44,41.07,44.36 48.00,42.42,44.40 46.58,43.78,44.43 45.17,45.17,44.46 43.78,46.58,44.50 42.42,48.00,44.53 41.07,49.44,44.56 39.74,50.90,44.59 38.43,52.37,44.61 37.14,53.87,44.64 35.87,55.38,44.66 34.62,56.91,44.69 33.40,58.45,44.71 32.19,60.01,44.73 31.01,61.57,44.75"/>
    </edge>
    <edge id="-loop_w.440" from="loop_w.832" to="loop_w.783" priority="10" shape="29.53,60.63,44.75 28.41,62.16,44.77 27.26,63.78,44.79 26.12,65.42,44.81 25.00,67.08,44.82 23.91,68.75,44.84 22.84,70.44,44.85 21.79,72.14,44.86 20.77,73.85,44.88 19.76,75.58,44.89 18.79,77.32,44.90 17.83,79.07,44.91 16.90,80.84,44.92 15.99,82.61,44.93 15.10,84.40,44.93 14.24,86.20,44.94 13.40,88.02,44.95 12.59,89.84,44.95 11.80,91.68,44.96 11.04,93.52,44.96 10.30,95.38,44.97 9.58,97.24,44.97 8.90,99.11,44.98 8.23,101.00,44.98 7.25,103.95,44.98">
        <lane id="-loop_w.440_0" index="0" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="33.68,63.85,44.75 32.67,65.23,44.77 31.56,66.80,44.79 30.45,68.39,44.81 29.37,69.98,44.82 28.33,71.59,44.84 27.29,73.22,44.85 26.28,74.86,44.86 25.29,76.52,44.88 24.32,78.18,44.89 23.38,79.86,44.90 22.46,81.55,44.91 21.56,83.26,44.92 20.68,84.98,44.93 19.82,86.70,44.93 18.99,88.43,44.94 18.18,90.19,44.95 17.40,91.94,44.95 16.64,93.72,44.96 15.91,95.49,44.96 15.19,97.30,44.97 14.50,99.08,44.97 13.84,100.88,44.98 13.20,102.69,44.98 12.28,105.47,44.98"/>
        <lane id="-loop_w.440_1" index="1" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="30.86,61.78,44.75 29.83,63.18,44.77 28.69,64.79,44.79 27.56,66.41,44.81 26.46,68.05,44.82 25.38,69.70,44.84 24.32,71.37,44.85 23.29,73.05,44.86 22.28,74.74,44.88 21.28,76.45,44.89 20.32,78.17,44.90 19.37,79.90,44.91 18.45,81.65,44.92 17.55,83.40,44.93 16.67,85.17,44.93 15.82,86.94,44.94 14.99,88.74,44.95 14.19,90.54,44.95 13.41,92.36,44.96 12.66,94.18,44.96 11.93,96.02,44.97 11.22,97.85,44.97 10.55,99.70,44.98 9.89,101.56,44.98 8.96,104.37,44.98"/>
    </edge>
    <edge id="-loop_w.489" from="loop_w.783" to="loop_w.734" priority="10" shape="7.25,103.95,44.98 6.39,106.70,44.99 5.82,108.61,44.99 5.28,110.54,44.99 4.77,112.46,44.99 4.29,114.40,45.00 3.82,116.34,45.00 3.39,118.29,45.00 2.98,120.25,45.00 2.60,122.21,45.00 2.24,124.17,45.00 1.91,126.14,45.00 1.60,128.11,45.00 1.33,130.09,45.00 1.08,132.07,45.00 0.85,134.06,45.00 0.65,136.04,45.00 0.48,138.03,45.00 0.33,140.02,45.00 0.21,142.02,45.00 0.12,144.01,45.00 0.05,146.01,45.00 0.01,148.00,45.00 0.00,152.13,45.00">
        <lane id="-loop_w.489_0" index="0" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="12.22,105.65,44.98 11.41,108.24,44.99 10.86,110.07,44.99 10.35,111.92,44.99 9.86,113.76,44.99 9.39,115.65,45.00 8.93,117.52,45.00 8.52,119.39,45.00 8.13,121.29,45.00 7.76,123.18,45.00 7.41,125.08,45.00 7.09,126.98,45.00 6.79,128.87,45.00 6.54,130.77,45.00 6.29,132.70,45.00 6.07,134.63,45.00 5.88,136.53,45.00 5.71,138.45,45.00 5.57,140.37,45.00 5.45,142.30,45.00 5.37,144.22,45.00 5.30,146.15,45.00 5.26,148.04,45.00 5.25,151.99,45.00"/>
        <lane id="-loop_w.489_1" index="1" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="8.88,104.61,44.98 8.06,107.21,44.99 7.50,109.10,44.99 6.97,111.00,44.99 6.47,112.89,44.99 5.99,114.82,45.00 5.52,116.73,45.00 5.10,118.66,45.00 4.70,120.60,45.00 4.32,122.53,45.00 3.96,124.47,45.00 3.64,126.42,45.00 3.33,128.36,45.00 3.07,130.32,45.00 2.82,132.28,45.00 2.59,134.25,45.00 2.39,136.20,45.00 2.22,138.17,45.00 2.08,140.14,45.00 1.96,142.11,45.00 1.87,144.08,45.00 1.80,146.06,45.00 1.76,148.01,45.00 1.75,151.98,45.00"/>
    </edge>
    <edge id="-loop_w.49" from="loop_w.1223" to="loop_w.1174" priority="10" shape="401.07,0.00,25.66 390.00,0.00,25.97 385.00,0.00,26.13 375.00,0.00,26.48 365.00,0.00,26.87 352.17,0.00,27.43">
        <lane id="-loop_w.49_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="401.07,5.25,25.66 390.00,5.25,25.97 385.00,5.25,26.13 375.00,5.25,26.48 365.00,5.25,26.87 352.17,5.25,27.43"/>
        <lane id="-loop_w.49_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="401.07,1.75,25.66 390.00,1.75,25.97 385.00,1.75,26.13 375.00,1.75,26.48 365.00,1.75,26.87 352.17,1.75,27.43"/>
    </edge>
    <edge id="-loop_w.538" from="loop_w.734" to="loop_w.685" priority="10">
        <lane id="-loop_w.538_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="5.25,152.28,45.00 5.25,201.07,45.00"/>
        <lane id="-loop_w.538_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="1.75,152.28,45.00 1.75,201.07,45.00"/>
    </edge>
    <edge id="-loop_w.587" from="loop_w.685" to="loop_w.636" priority="10">
        <lane id="-loop_w.587_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="5.25,201.07,45.00 5.25,250.00,45.00"/>
        <lane id="-loop_w.587_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="1.75,201.07,45.00 1.75,250.00,45.00"/>
    </edge>
    <edge id="-loop_w.636" from="loop_w.636" to="loop_w.587" priority="10">
        <lane id="-loop_w.636_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="5.25,250.00,45.00 5.25,298.93,45.00"/>
        <lane id="-loop_w.636_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="1.75,250.00,45.00 1.75,298.93,45.00"/>
    </edge>
    <edge id="-loop_w.685" from="loop_w.587" to="loop_w.538" priority="10">
        <lane id="-loop_w.685_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="5.25,298.93,45.00 5.25,347.72,45.00"/>
        <lane id="-loop_w.685_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="1.75,298.93,45.00 1.75,347.72,45.00"/>
    </edge>
    <edge id="-loop_w.734" from="loop_w.538" to="loop_w.489" priority="10" shape="0.00,347.87,45.00 0.01,352.00,45.00 0.05,353.99,45.00 0.12,355.99,45.00 0.21,357.98,45.00 0.33,359.98,45.00 0.48,361.97,45.00 0.65,363.96,45.00 0.85,365.94,45.00 1.08,367.93,45.00 1.33,369.91,45.00 1.60,371.89,45.00 1.91,373.86,45.00 2.24,375.83,45.00 2.60,377.79,45.00 2.98,379.75,45.00 3.39,381.71,45.00 3.82,383.66,45.00 4.29,385.60,45.00 4.77,387.54,44.99 5.28,389.46,44.99 5.82,391.39,44.99 6.39,393.30,44.99 7.25,396.05,44.98">
        <lane id="-loop_w.734_0" index="0" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="5.25,348.01,45.00 5.26,351.96,45.00 5.30,353.85,45.00 5.37,355.78,45.00 5.45,357.70,45.00 5.57,359.63,45.00 5.71,361.55,45.00 5.88,363.47,45.00 6.07,365.37,45.00 6.29,367.30,45.00 6.54,369.23,45.00 6.79,371.13,45.00 7.09,373.02,45.00 7.41,374.92,45.00 7.76,376.82,45.00 8.13,378.71,45.00 8.52,380.61,45.00 8.93,382.48,45.00 9.39,384.35,45.00 9.86,386.24,44.99 10.35,388.08,44.99 10.86,389.93,44.99 11.41,391.76,44.99 12.22,394.35,44.98"/>
        <lane id="-loop_w.734_1" index="1" allow="passenger" speed="22.22" length="47.59" width="3.50" shape="1.75,348.02,45.00 1.76,351.99,45.00 1.80,353.94,45.00 1.87,355.92,45.00 1.96,357.89,45.00 2.08,359.86,45.00 2.22,361.83,45.00 2.39,363.80,45.00 2.59,365.75,45.00 2.82,367.72,45.00 3.07,369.68,45.00 3.33,371.64,45.00 3.64,373.58,45.00 3.96,375.53,45.00 4.32,377.47,45.00 4.70,379.40,45.00 5.10,381.34,45.00 5.52,383.27,45.00 5.99,385.18,45.00 6.47,387.11,44.99 6.97,389.00,44.99 7.50,390.90,44.99 8.06,392.79,44.99 8.88,395.39,44.98"/>
    </edge>
    <edge id="-loop_w.783" from="loop_w.489" to="loop_w.440" priority="10" shape="7.25,396.05,44.98 8.23,399.00,44.98 8.90,400.89,44.98 9.58,402.76,44.97 10.30,404.62,44.97 11.04,406.48,44.96 11.80,408.32,44.96 12.59,410.16,44.95 13.40,411.98,44.95 14.24,413.79,44.94 15.10,415.60,44.93 15.99,417.39,44.93 16.90,419.16,44.92 17.83,420.93,44.91 18.79,422.68,44.90 19.76,424.42,44.89 20.77,426.15,44.88 21.79,427.86,44.86 22.84,429.56,44.85 23.91,431.25,44.84 25.00,432.92,44.82 26.12,434.58,44.81 27.26,436.22,44.79 28.41,437.84,44.77 29.53,439.37,44.75">
        <lane id="-loop_w.783_0" index="0" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="12.28,394.53,44.98 13.20,397.31,44.98 13.84,399.12,44.98 14.50,400.92,44.97 15.19,402.70,44.97 15.91,404.51,44.96 16.64,406.28,44.96 17.40,408.06,44.95 18.18,409.81,44.95 18.99,411.56,44.94 19.82,413.30,44.93 20.68,415.02,44.93 21.56,416.74,44.92 22.46,418.45,44.91 23.38,420.14,44.90 24.32,421.82,44.89 25.29,423.48,44.88 26.28,425.14,44.86 27.29,426.78,44.85 28.33,428.41,44.84 29.37,430.02,44.82 30.45,431.61,44.81 31.56,433.20,44.79 32.67,434.77,44.77 33.68,436.15,44.75"/>
        <lane id="-loop_w.783_1" index="1" allow="passenger" speed="22.22" length="47.55" width="3.50" shape="8.96,395.63,44.98 9.89,398.44,44.98 10.55,400.30,44.98 11.22,402.15,44.97 11.93,403.98,44.97 12.66,405.82,44.96 13.41,407.64,44.96 14.19,409.46,44.95 14.99,411.26,44.95 15.82,413.05,44.94 16.67,414.83,44.93 17.55,416.60,44.93 18.45,418.35,44.92 19.37,420.10,44.91 20.32,421.83,44.90 21.28,423.55,44.89 22.28,425.26,44.88 23.29,426.95,44.86 24.32,428.63,44.85 25.38,430.30,44.84 26.46,431.95,44.82 27.56,433.59,44.81 28.69,435.21,44.79 29.83,436.82,44.77 30.86,438.22,44.75"/>
    </edge>
    <edge id="-loop_w.832" from="loop_w.440" to="loop_w.391" priority="10" shape="29.53,439.37,44.75 30.80,441.05,44.73 32.02,442.63,44.71 33.26,444.19,44.69 34.52,445.74,44.66 35.81,447.26,44.64 37.11,448.78,44.61 38.44,450.27,44.59 39.78,451.75,44.56 41.15,453.20,44.53 42.53,454.64,44.50 43.93,456.07,44.46 45.36,457.47,44.43 46.79,458.85,44.40 48.25,460.22,44.36 49.73,461.56,44.32 51.22,462.89,44.28 52.74,464.19,44.24 54.26,465.48,44.20 55.81,466.74,44.15 57.37,467.98,44.11 58.95,469.20,44.06 60.54,470.41,44.01 62.16,471.59,43.96 64.52,473.26,43.88">
        <lane id="-loop_w.832_0" index="0" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="33.81,436.32,44.75 34.97,437.86,44.73 36.15,439.39,44.71 37.35,440.90,44.69 38.56,442.39,44.66 39.81,443.86,44.64 41.06,445.33,44.61 42.34,446.76,44.59 43.63,448.19,44.56 44.95,449.58,44.53 46.30,450.99,44.50 47.64,452.36,44.46 49.02,453.71,44.43 50.41,455.05,44.40 51.81,456.36,44.36 53.24,457.66,44.32 54.67,458.94,44.28 56.14,460.19,44.24 57.61,461.44,44.20 59.10,462.65,44.15 60.61,463.85,44.11 62.14,465.03,44.06 63.68,466.20,44.01 65.22,467.32,43.96 67.44,468.89,43.88"/>
        <lane id="-loop_w.832_1" index="1" allow="passenger" speed="22.22" length="47.57" width="3.50" shape="31.01,438.43,44.75 32.19,439.99,44.73 33.40,441.55,44.71 34.62,443.09,44.69 35.87,444.62,44.66 37.14,446.13,44.64 38.43,447.63,44.61 39.74,449.10,44.59 41.06,450.56,44.56 42.42,451.99,44.53 43.79,453.42,44.50 45.17,454.83,44.46 46.58,456.22,44.43 48.00,457.58,44.40 49.44,458.93,44.36 50.90,460.26,44.32 52.37,461.57,44.28 53.87,462.86,44.24 55.38,464.13,44.20 56.91,465.38,44.15 58.45,466.60,44.11 60.01,467.81,44.06 61.59,469.01,44.01 63.18,470.17,43.96 65.42,471.75,43.88"/>
    </edge>
    <edge id="-loop_w.881" from="loop_w.391" to="loop_w.343" priority="10" shape="64.52,473.26,43.88 67.08,475.00,43.80 68.75,476.09,43.74 70.44,477.16,43.68 72.14,478.21,43.62 73.85,479.23,43.56 75.58,480.23,43.50 77.32,481.21,43.43 79.07,482.17,43.36 80.84,483.10,43.30 82.61,484.01,43.22 84.40,484.90,43.15 86.20,485.76,43.08 88.02,486.60,43.00 89.84,487.41,42.93 91.68,488.20,42.85 93.52,488.96,42.77 95.38,489.70,42.69 97.24,490.42,42.60 99.11,491.10,42.52 101.00,491.77,42.43 102.89,492.41,42.34 104.79,493.02,42.25 106.70,493.61,42.16 108.49,494.14,42.07">
        <lane id="-loop_w.881_0" index="0" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="67.59,469.00,43.88 70.00,470.64,43.80 71.59,471.67,43.74 73.22,472.71,43.68 74.86,473.72,43.62 76.51,474.70,43.56 78.18,475.67,43.50 79.87,476.62,43.43 81.55,477.54,43.36 83.26,478.44,43.30 84.98,479.32,43.22 86.70,480.18,43.15 88.43,481.01,43.08 90.19,481.82,43.00 91.94,482.60,42.93 93.72,483.36,42.85 95.49,484.09,42.77 97.30,484.81,42.69 99.08,485.50,42.60 100.88,486.16,42.52 102.72,486.81,42.43 104.53,487.42,42.34 106.37,488.01,42.25 108.22,488.59,42.16 109.84,489.06,42.08"/>
        <lane id="-loop_w.881_1" index="1" allow="passenger" speed="22.22" length="47.56" width="3.50" shape="65.62,471.89,43.88 68.05,473.55,43.80 69.70,474.62,43.74 71.37,475.68,43.68 73.05,476.71,43.62 74.74,477.72,43.56 76.45,478.71,43.50 78.17,479.68,43.43 79.90,480.63,43.36 81.65,481.55,43.30 83.40,482.45,43.22 85.17,483.33,43.15 86.94,484.18,43.08 88.74,485.01,43.00 90.54,485.81,42.93 92.36,486.59,42.85 94.18,487.34,42.77 96.02,488.07,42.69 97.85,488.78,42.60 99.70,489.45,42.52 101.57,490.12,42.43 103.44,490.75,42.34 105.32,491.35,42.25 107.21,491.94,42.16 108.85,492.42,42.08"/>
    </edge>
    <edge id="-loop_w.930" from="loop_w.343" to="loop_w.294" priority="10" shape="108.49,494.14,42.07 110.54,494.72,41.97 112.46,495.23,41.88 114.40,495.71,41.78 116.34,496.17,41.68 118.29,496.61,41.58 120.25,497.02,41.48 122.21,497.40,41.38 124.17,497.76,41.27 126.14,498.09,41.17 128.11,498.40,41.06 130.09,498.67,40.95 132.07,498.92,40.84 134.06,499.15,40.73 136.04,499.35,40.62 138.03,499.52,40.51 140.02,499.67,40.40 142.02,499.79,40.28 144.01,499.88,40.17 146.01,499.95,40.05 148.00,499.99,39.93 150.00,500.00,39.82 156.80,500.00,39.41">
        <lane id="-loop_w.930_0" index="0" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="110.06,489.13,42.06 111.93,489.66,41.97 113.76,490.14,41.88 115.64,490.61,41.78 117.52,491.06,41.68 119.41,491.48,41.58 121.29,491.87,41.48 123.18,492.24,41.38 125.08,492.59,41.27 126.98,492.91,41.17 128.87,493.21,41.06 130.77,493.46,40.95 132.70,493.71,40.84 134.63,493.93,40.73 136.53,494.12,40.62 138.45,494.29,40.51 140.37,494.43,40.40 142.30,494.55,40.28 144.22,494.63,40.17 146.15,494.70,40.05 148.07,494.74,39.93 150.01,494.75,39.82 156.80,494.75,39.41"/>
        <lane id="-loop_w.930_1" index="1" allow="passenger" speed="22.22" length="47.82" width="3.50" shape="109.11,492.50,42.06 111.00,493.03,41.97 112.89,493.53,41.88 114.81,494.01,41.78 116.73,494.47,41.68 118.66,494.90,41.58 120.60,495.30,41.48 122.53,495.68,41.38 124.47,496.04,41.27 126.42,496.36,41.17 128.36,496.67,41.06 130.32,496.93,40.95 132.28,497.18,40.84 134.25,497.41,40.73 136.20,497.61,40.62 138.17,497.78,40.51 140.14,497.92,40.40 142.11,498.04,40.28 144.08,498.13,40.17 146.06,498.20,40.05 148.02,498.24,39.93 150.00,498.25,39.82 156.80,498.25,39.41"/>
    </edge>
    <edge id="-loop_w.979" from="loop_w.294" to="loop_w.245" priority="10" shape="156.80,500.00,39.41 180.00,500.00,37.96 205.64,500.00,36.29">
        <lane id="-loop_w.979_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="156.80,494.75,39.41 180.00,494.75,37.96 205.64,494.75,36.29"/>
        <lane id="-loop_w.979_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="156.80,498.25,39.41 180.00,498.25,37.96 205.64,498.25,36.29"/>
    </edge>
    <edge id="-loop_w.98" from="loop_w.1174" to="loop_w.1125" priority="10" shape="352.17,0.00,27.43 340.00,0.00,28.00 330.00,0.00,28.51 315.00,0.00,29.32 303.30,0.00,29.99">
        <lane id="-loop_w.98_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="352.17,5.25,27.43 340.00,5.25,28.00 330.00,5.25,28.51 315.00,5.25,29.32 303.30,5.25,29.99"/>
        <lane id="-loop_w.98_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="352.17,1.75,27.43 340.00,1.75,28.00 330.00,1.75,28.51 315.00,1.75,29.32 303.30,1.75,29.99"/>
    </edge>
    <edge id="-ramp_n" from="N" to="ramp_n.100" priority="3">
        <lane id="-ramp_n_0" index="0" allow="passenger" speed="13.89" length="35.00" width="3.50" shape="448.25,485.00,25.00 448.25,450.00,25.00"/>
    </edge>
    <edge id="-ramp_n.100" from="ramp_n.50" to="T2" priority="3">
        <lane id="-ramp_n.100_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="448.25,400.00,25.00 448.25,361.50,25.00"/>
    </edge>
    <edge id="-ramp_n.50" from="ramp_n.100" to="ramp_n.50" priority="3">
        <lane id="-ramp_n.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="448.25,450.00,25.00 448.25,400.00,25.00"/>
    </edge>
    <edge id="-ramp_s" from="T1" to="ramp_s.100" priority="3">
        <lane id="-ramp_s_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="448.25,138.50,25.00 448.25,100.00,25.00"/>
    </edge>
    <edge id="-ramp_s.100" from="ramp_s.50" to="S" priority="3">
        <lane id="-ramp_s.100_0" index="0" allow="passenger" speed="13.89" length="35.00" width="3.50" shape="448.25,50.00,25.00 448.25,15.00,25.00"/>
    </edge>
    <edge id="-ramp_s.50" from="ramp_s.100" to="ramp_s.50" priority="3">
        <lane id="-ramp_s.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="448.25,100.00,25.00 448.25,50.00,25.00"/>
    </edge>
    <edge id="-town_e" from="T2" to="town_e.442" priority="3">
        <lane id="-town_e_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="461.50,348.25,25.00 499.14,348.25,25.00"/>
    </edge>
    <edge id="-town_e.147" from="town_e.344" to="town_e.295" priority="3" shape="596.74,347.34,25.00 598.31,345.56,25.00 599.24,343.83,25.00 599.81,341.95,25.00 600.00,340.00,25.00 600.00,299.14,25.00">
        <lane id="-town_e.147_0" index="0" allow="passenger" speed="13.89" length="47.25" width="3.50" shape="595.83,345.73,25.00 596.86,344.55,25.00 597.62,343.16,25.00 598.09,341.61,25.00 598.25,339.91,25.00 598.25,299.14,25.00"/>
    </edge>
    <edge id="-town_e.197" from="town_e.295" to="town_e.246" priority="3">
        <lane id="-town_e.197_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="598.25,299.14,25.00 598.25,250.00,25.00"/>
    </edge>
    <edge id="-town_e.246" from="town_e.246" to="town_e.197" priority="3">
        <lane id="-town_e.246_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="598.25,250.00,25.00 598.25,200.86,25.00"/>
    </edge>
    <edge id="-town_e.295" from="town_e.197" to="town_e.147" priority="3" shape="600.00,200.86,25.00 600.00,160.00,25.00 599.81,158.05,25.00 599.24,156.17,25.00 598.31,154.44,25.00 597.07,152.93,25.00 596.74,152.66,25.00">
        <lane id="-town_e.295_0" index="0" allow="passenger" speed="13.89" length="47.44" width="3.50" shape="598.25,200.86,25.00 598.25,160.09,25.00 598.09,158.39,25.00 597.62,156.84,25.00 596.85,155.42,25.00 595.75,154.08,25.00"/>
    </edge>
    <edge id="-town_e.344" from="town_e.147" to="town_e.98" priority="3" shape="596.74,152.66,25.00 593.83,150.76,25.00 591.95,150.19,25.00 590.00,150.00,25.00 548.27,150.00,25.00">
        <lane id="-town_e.344_0" index="0" allow="passenger" speed="13.89" length="45.09" width="3.50" shape="593.25,152.47,25.00 593.08,152.36,25.00 591.61,151.91,25.00 589.91,151.75,25.00 548.27,151.75,25.00"/>
    </edge>
    <edge id="-town_e.393" from="town_e.98" to="town_e.49" priority="3">
        <lane id="-town_e.393_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="548.27,151.75,25.00 499.14,151.75,25.00"/>
    </edge>
    <edge id="-town_e.442" from="town_e.49" to="T1" priority="3">
        <lane id="-town_e.442_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="499.14,151.75,25.00 461.50,151.75,25.00"/>
    </edge>
    <edge id="-town_e.49" from="town_e.442" to="town_e.393" priority="3">
        <lane id="-town_e.49_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="499.14,348.25,25.00 548.27,348.25,25.00"/>
    </edge>
    <edge id="-town_e.98" from="town_e.393" to="town_e.344" priority="3" shape="548.27,350.00,25.00 590.00,350.00,25.00 591.95,349.81,25.00 593.83,349.24,25.00 596.74,347.34,25.00">
        <lane id="-town_e.98_0" index="0" allow="passenger" speed="13.89" length="44.95" width="3.50" shape="548.27,348.25,25.00 589.91,348.25,25.00 591.61,348.09,25.00 593.14,347.60,25.00"/>
    </edge>
    <edge id="-town_w" from="T2" to="town_w.442" priority="3">
        <lane id="-town_w_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="438.50,351.75,25.00 400.86,351.75,25.00"/>
    </edge>
    <edge id="-town_w.147" from="town_w.344" to="town_w.295" priority="3" shape="303.26,347.34,25.00 302.93,347.07,25.00 301.68,345.56,25.00 300.76,343.83,25.00 300.19,341.95,25.00 300.00,340.00,25.00 300.00,299.14,25.00">
        <lane id="-town_w.147_0" index="0" allow="passenger" speed="13.89" length="50.55" width="3.50" shape="302.05,348.61,25.00 301.69,348.32,25.00 300.22,346.54,25.00 299.13,344.50,25.00 298.47,342.29,25.00 298.25,340.09,25.00 298.25,299.14,25.00"/>
    </edge>
    <edge id="-town_w.197" from="town_w.295" to="town_w.246" priority="3">
        <lane id="-town_w.197_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="298.25,299.14,25.00 298.25,250.00,25.00"/>
    </edge>
    <edge id="-town_w.246" from="town_w.246" to="town_w.197" priority="3">
        <lane id="-town_w.246_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="298.25,250.00,25.00 298.25,200.86,25.00"/>
    </edge>
    <edge id="-town_w.295" from="town_w.197" to="town_w.147" priority="3" shape="300.00,200.86,25.00 300.00,160.00,25.00 300.19,158.05,25.00 300.76,156.17,25.00 301.68,154.44,25.00 303.26,152.66,25.00">
        <lane id="-town_w.295_0" index="0" allow="passenger" speed="13.89" length="49.73" width="3.50" shape="298.25,200.86,25.00 298.25,159.91,25.00 298.47,157.71,25.00 299.13,155.50,25.00 300.23,153.43,25.00 301.51,152.00,25.00"/>
    </edge>
    <edge id="-town_w.344" from="town_w.147" to="town_w.98" priority="3" shape="303.26,152.66,25.00 306.17,150.76,25.00 308.05,150.19,25.00 310.00,150.00,25.00 351.73,150.00,25.00">
        <lane id="-town_w.344_0" index="0" allow="passenger" speed="13.89" length="47.36" width="3.50" shape="304.63,149.67,25.00 305.42,149.16,25.00 307.71,148.47,25.00 309.91,148.25,25.00 351.73,148.25,25.00"/>
    </edge>
    <edge id="-town_w.393" from="town_w.98" to="town_w.49" priority="3">
        <lane id="-town_w.393_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="351.73,148.25,25.00 400.86,148.25,25.00"/>
    </edge>
    <edge id="-town_w.442" from="town_w.49" to="T1" priority="3">
        <lane id="-town_w.442_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="400.86,148.25,25.00 438.50,148.25,25.00"/>
    </edge>
    <edge id="-town_w.49" from="town_w.442" to="town_w.393" priority="3">
        <lane id="-town_w.49_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="400.86,351.75,25.00 351.73,351.75,25.00"/>
    </edge>
    <edge id="-town_w.98" from="town_w.393" to="town_w.344" priority="3" shape="351.73,350.00,25.00 310.00,350.00,25.00 308.05,349.81,25.00 306.17,349.24,25.00 303.26,347.34,25.00">
        <lane id="-town_w.98_0" index="0" allow="passenger" speed="13.89" length="47.50" width="3.50" shape="351.73,351.75,25.00 309.91,351.75,25.00 307.71,351.53,25.00 305.42,350.84,25.00 304.52,350.25,25.00"/>
    </edge>
    <edge id="loop_e" from="S" to="loop_e.49" priority="10" shape="450.00,0.00,25.00 465.00,0.00,24.94 475.00,0.00,24.82 485.00,0.00,24.66 490.00,0.00,24.55 498.93,0.00,24.34">
        <lane id="loop_e_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="461.50,-5.25,24.95 465.00,-5.25,24.94 475.00,-5.25,24.82 485.00,-5.25,24.66 490.00,-5.25,24.55 498.93,-5.25,24.34"/>
        <lane id="loop_e_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="461.50,-1.75,24.95 465.00,-1.75,24.94 475.00,-1.75,24.82 485.00,-1.75,24.66 490.00,-1.75,24.55 498.93,-1.75,24.34"/>
    </edge>
    <edge id="loop_e.1028" from="loop_e.1028" to="loop_e.1077" priority="10">
        <lane id="loop_e.1028_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="694.36,505.25,13.71 645.54,505.25,16.95"/>
        <lane id="loop_e.1028_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="694.36,501.75,13.71 645.54,501.75,16.95"/>
    </edge>
    <edge id="loop_e.1077" from="loop_e.1077" to="loop_e.1125" priority="10" shape="645.54,500.00,16.95 620.00,500.00,18.59 610.00,500.00,19.21 596.70,500.00,20.01">
        <lane id="loop_e.1077_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="645.54,505.25,16.95 620.00,505.25,18.59 610.00,505.25,19.21 596.70,505.25,20.01"/>
        <lane id="loop_e.1077_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="645.54,501.75,16.95 620.00,501.75,18.59 610.00,501.75,19.21 596.70,501.75,20.01"/>
    </edge>
    <edge id="loop_e.1125" from="loop_e.1125" to="loop_e.1174" priority="10" shape="596.70,500.00,20.01 585.00,500.00,20.68 570.00,500.00,21.49 560.00,500.00,22.00 547.83,500.00,22.57">
        <lane id="loop_e.1125_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,505.25,20.01 585.00,505.25,20.68 570.00,505.25,21.49 560.00,505.25,22.00 547.83,505.25,22.57"/>
        <lane id="loop_e.1125_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,501.75,20.01 585.00,501.75,20.68 570.00,501.75,21.49 560.00,501.75,22.00 547.83,501.75,22.57"/>
    </edge>
    <edge id="loop_e.1174" from="loop_e.1174" to="loop_e.1223" priority="10" shape="547.83,500.00,22.57 535.00,500.00,23.13 525.00,500.00,23.52 515.00,500.00,23.87 510.00,500.00,24.03 498.93,500.00,24.34">
        <lane id="loop_e.1174_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="547.83,505.25,22.57 535.00,505.25,23.13 525.00,505.25,23.52 515.00,505.25,23.87 510.00,505.25,24.03 498.93,505.25,24.34"/>
        <lane id="loop_e.1174_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="547.83,501.75,22.57 535.00,501.75,23.13 525.00,501.75,23.52 515.00,501.75,23.87 510.00,501.75,24.03 498.93,501.75,24.34"/>
    </edge>
    <edge id="loop_e.1223" from="loop_e.1223" to="N" priority="10" shape="498.93,500.00,24.34 490.00,500.00,24.55 485.00,500.00,24.66 475.00,500.00,24.82 465.00,500.00,24.94 450.00,500.00,25.00">
        <lane id="loop_e.1223_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="498.93,505.25,24.34 490.00,505.25,24.55 485.00,505.25,24.66 475.00,505.25,24.82 465.00,505.25,24.94 461.50,505.25,24.95"/>
        <lane id="loop_e.1223_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="498.93,501.75,24.34 490.00,501.75,24.55 485.00,501.75,24.66 475.00,501.75,24.82 465.00,501.75,24.94 461.50,501.75,24.95"/>
    </edge>
    <edge id="loop_e.147" from="loop_e.147" to="loop_e.196" priority="10" shape="596.70,0.00,20.01 610.00,0.00,19.21 620.00,0.00,18.59 645.54,0.00,16.95">
        <lane id="loop_e.147_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,-5.25,20.01 610.00,-5.25,19.21 620.00,-5.25,18.59 645.54,-5.25,16.95"/>
        <lane id="loop_e.147_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="596.70,-1.75,20.01 610.00,-1.75,19.21 620.00,-1.75,18.59 645.54,-1.75,16.95"/>
    </edge>
    <edge id="loop_e.196" from="loop_e.196" to="loop_e.245" priority="10">
        <lane id="loop_e.196_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="645.54,-5.25,16.95 694.36,-5.25,13.71"/>
        <lane id="loop_e.196_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="645.54,-1.75,16.95 694.36,-1.75,13.71"/>
    </edge>
    <edge id="loop_e.245" from="loop_e.245" to="loop_e.294" priority="10" shape="694.36,0.00,13.71 720.00,0.00,12.04 743.20,0.00,10.59">
        <lane id="loop_e.245_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="694.36,-5.25,13.71 720.00,-5.25,12.04 743.20,-5.25,10.59"/>
        <lane id="loop_e.245_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="694.36,-1.75,13.71 720.00,-1.75,12.04 743.20,-1.75,10.59"/>
    </edge>
    <edge id="loop_e.294" from="loop_e.294" to="loop_e.343" priority="10" shape="743.20,0.00,10.59 750.00,0.00,10.18 752.00,0.01,10.07 753.99,0.05,9.95 755.99,0.12,9.83 757.98,0.21,9.72 759.98,0.33,9.60 761.97,0.48,9.49 763.96,0.65,9.38 765.94,0.85,9.27 767.93,1.08,9.16 769.91,1.33,9.05 771.89,1.60,8.94 773.86,1.91,8.83 775.83,2.24,8.73 777.79,2.60,8.62 779.75,2.98,8.52 781.71,3.39,8.42 783.66,3.82,8.32 785.60,4.29,8.22 787.54,4.77,8.12 789.46,5.28,8.03 791.51,5.86,7.93">
        <lane id="loop_e.294_0" index="0" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="743.20,-5.25,10.59 750.01,-5.25,10.18 752.07,-5.24,10.07 754.13,-5.20,9.95 756.20,-5.13,9.83 758.26,-5.03,9.72 760.33,-4.91,9.60 762.39,-4.75,9.49 764.45,-4.58,9.38 766.51,-4.37,9.27 768.56,-4.13,9.16 770.59,-3.88,9.05 772.65,-3.59,8.94 774.70,-3.27,8.83 776.74,-2.93,8.73 778.76,-2.56,8.62 780.79,-2.17,8.52 782.81,-1.74,8.42 784.84,-1.29,8.32 786.85,-0.81,8.22 788.84,-0.32,8.12 790.85,0.22,8.03 792.80,0.77,7.94"/>
        <lane id="loop_e.294_1" index="1" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="743.20,-1.75,10.59 750.00,-1.75,10.18 752.02,-1.74,10.07 754.04,-1.70,9.95 756.06,-1.63,9.83 758.07,-1.54,9.72 760.10,-1.42,9.60 762.11,-1.26,9.49 764.12,-1.09,9.38 766.13,-0.89,9.27 768.14,-0.66,9.16 770.14,-0.41,9.05 772.14,-0.13,8.94 774.14,0.18,8.83 776.13,0.52,8.73 778.11,0.88,8.62 780.10,1.26,8.52 782.08,1.68,8.42 784.05,2.12,8.32 786.02,2.59,8.22 787.97,3.07,8.12 789.92,3.59,8.03 791.84,4.14,7.94"/>
    </edge>
    <edge id="loop_e.343" from="loop_e.343" to="loop_e.391" priority="10" shape="791.51,5.86,7.93 793.30,6.39,7.84 795.21,6.98,7.75 797.11,7.59,7.66 799.00,8.23,7.57 800.89,8.90,7.48 802.76,9.58,7.40 804.62,10.30,7.31 806.48,11.04,7.23 808.32,11.80,7.15 810.16,12.59,7.07 811.98,13.40,7.00 813.80,14.24,6.92 815.60,15.10,6.85 817.39,15.99,6.78 819.16,16.90,6.70 820.93,17.83,6.64 822.68,18.79,6.57 824.42,19.76,6.50 826.15,20.77,6.44 827.86,21.79,6.38 829.56,22.84,6.32 831.25,23.91,6.26 832.92,25.00,6.20 835.48,26.74,6.12">
        <lane id="loop_e.343_0" index="0" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="793.14,0.87,7.92 794.82,1.37,7.84 796.79,1.97,7.75 798.75,2.60,7.66 800.72,3.27,7.57 802.66,3.96,7.48 804.60,4.66,7.40 806.54,5.41,7.31 808.45,6.17,7.23 810.36,6.96,7.15 812.26,7.78,7.07 814.15,8.62,7.00 816.03,9.49,6.92 817.90,10.38,6.85 819.76,11.30,6.78 821.58,12.24,6.70 823.41,13.20,6.64 825.22,14.20,6.57 827.02,15.20,6.50 828.82,16.25,6.44 830.58,17.30,6.38 832.34,18.39,6.32 834.09,19.49,6.26 835.84,20.64,6.20 838.31,22.32,6.12"/>
        <lane id="loop_e.343_1" index="1" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="792.15,4.22,7.92 793.81,4.72,7.84 795.74,5.31,7.75 797.66,5.93,7.66 799.57,6.58,7.57 801.48,7.25,7.48 803.37,7.94,7.40 805.26,8.67,7.31 807.14,9.42,7.23 809.00,10.19,7.15 810.86,10.99,7.07 812.70,11.81,7.00 814.54,12.66,6.92 816.37,13.53,6.85 818.18,14.43,6.78 819.97,15.35,6.70 821.76,16.29,6.64 823.53,17.26,6.57 825.29,18.24,6.50 827.04,19.26,6.44 828.77,20.29,6.38 830.49,21.36,6.32 832.20,22.44,6.26 833.89,23.55,6.20 836.35,25.21,6.12"/>
    </edge>
    <edge id="loop_e.391" from="loop_e.391" to="loop_e.440" priority="10" shape="835.48,26.74,6.12 837.84,28.41,6.04 839.46,29.59,5.99 841.05,30.80,5.94 842.63,32.02,5.89 844.19,33.26,5.85 845.74,34.52,5.80 847.26,35.81,5.76 848.78,37.11,5.72 850.27,38.44,5.68 851.75,39.78,5.64 853.20,41.15,5.60 854.64,42.53,5.57 856.07,43.93,5.54 857.47,45.36,5.50 858.85,46.79,5.47 860.22,48.25,5.44 861.56,49.73,5.41 862.89,51.22,5.39 864.19,52.74,5.36 865.47,54.26,5.34 866.74,55.81,5.31 867.98,57.37,5.29 869.20,58.95,5.27 870.47,60.63,5.25">
        <lane id="loop_e.391_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="838.63,22.54,6.12 840.90,24.14,6.04 842.60,25.38,5.99 844.24,26.63,5.94 845.87,27.89,5.89 847.48,29.17,5.85 849.09,30.48,5.80 850.66,31.81,5.76 852.23,33.16,5.72 853.78,34.54,5.68 855.31,35.93,5.64 856.82,37.35,5.60 858.29,38.76,5.57 859.78,40.22,5.54 861.23,41.70,5.50 862.65,43.17,5.47 864.08,44.69,5.44 865.46,46.22,5.41 866.84,47.77,5.39 868.19,49.34,5.36 869.51,50.91,5.34 870.83,52.51,5.31 872.11,54.13,5.29 873.37,55.76,5.27 874.57,57.35,5.25"/>
        <lane id="loop_e.391_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="836.61,25.39,6.12 838.86,26.99,6.04 840.51,28.19,5.99 842.11,29.41,5.94 843.71,30.64,5.89 845.29,31.90,5.85 846.86,33.17,5.80 848.39,34.48,5.76 849.93,35.79,5.72 851.44,37.14,5.68 852.94,38.50,5.64 854.41,39.88,5.60 855.86,41.27,5.57 857.31,42.69,5.54 858.72,44.14,5.50 860.12,45.58,5.47 861.51,47.06,5.44 862.86,48.56,5.41 864.21,50.07,5.39 865.52,51.61,5.36 866.82,53.14,5.34 868.10,54.71,5.31 869.36,56.29,5.29 870.59,57.89,5.27 871.78,59.46,5.25"/>
    </edge>
    <edge id="loop_e.440" from="loop_e.440" to="loop_e.489" priority="10" shape="870.47,60.63,5.25 871.59,62.16,5.23 872.74,63.78,5.21 873.88,65.42,5.19 875.00,67.08,5.18 876.09,68.75,5.16 877.16,70.44,5.15 878.21,72.14,5.14 879.23,73.85,5.12 880.24,75.58,5.11 881.21,77.32,5.10 882.17,79.07,5.09 883.10,80.84,5.08 884.01,82.61,5.07 884.90,84.40,5.07 885.76,86.20,5.06 886.59,88.02,5.05 887.41,89.84,5.05 888.20,91.68,5.04 888.96,93.52,5.04 889.70,95.38,5.03 890.42,97.24,5.03 891.10,99.11,5.02 891.77,101.00,5.02 892.75,103.95,5.01">
        <lane id="loop_e.440_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="874.79,57.65,5.25 875.85,59.09,5.23 877.04,60.76,5.21 878.21,62.45,5.19 879.37,64.18,5.18 880.51,65.91,5.16 881.61,67.66,5.15 882.70,69.42,5.14 883.75,71.18,5.12 884.80,72.98,5.11 885.80,74.78,5.10 886.80,76.59,5.09 887.76,78.42,5.08 888.70,80.24,5.07 889.62,82.10,5.07 890.52,83.98,5.06 891.37,85.85,5.05 892.22,87.73,5.05 893.04,89.64,5.04 893.83,91.55,5.04 894.59,93.46,5.03 895.34,95.40,5.03 896.04,97.34,5.02 896.74,99.31,5.02 897.69,102.16,5.01"/>
        <lane id="loop_e.440_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="871.97,59.71,5.25 873.01,61.14,5.23 874.17,62.77,5.21 875.32,64.43,5.19 876.46,66.11,5.18 877.56,67.80,5.16 878.64,69.51,5.15 879.71,71.23,5.14 880.74,72.96,5.12 881.76,74.71,5.11 882.74,76.47,5.10 883.71,78.24,5.09 884.65,80.03,5.08 885.57,81.82,5.07 886.47,83.63,5.07 887.35,85.46,5.06 888.18,87.30,5.05 889.01,89.14,5.05 889.81,91.00,5.04 890.58,92.86,5.04 891.33,94.74,5.03 892.06,96.63,5.03 892.75,98.52,5.02 893.43,100.44,5.02 894.37,103.26,5.01"/>
    </edge>
    <edge id="loop_e.489" from="loop_e.489" to="loop_e.538" priority="10" shape="892.75,103.95,5.01 893.61,106.70,5.01 894.18,108.61,5.01 894.71,110.54,5.01 895.23,112.46,5.01 895.71,114.40,5.00 896.18,116.34,5.00 896.61,118.29,5.00 897.02,120.25,5.00 897.40,122.21,5.00 897.76,124.17,5.00 898.09,126.14,5.00 898.40,128.11,5.00 898.67,130.09,5.00 898.92,132.07,5.00 899.15,134.06,5.00 899.35,136.04,5.00 899.52,138.03,5.00 899.67,140.02,5.00 899.79,142.02,5.00 899.88,144.01,5.00 899.95,146.01,5.00 899.99,148.00,5.00 900.00,152.13,5.00">
        <lane id="loop_e.489_0" index="0" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="897.80,102.52,5.01 898.63,105.16,5.01 899.23,107.16,5.01 899.78,109.16,5.01 900.31,111.14,5.01 900.81,113.15,5.00 901.29,115.16,5.00 901.74,117.19,5.00 902.17,119.21,5.00 902.56,121.24,5.00 902.93,123.26,5.00 903.27,125.30,5.00 903.59,127.35,5.00 903.88,129.41,5.00 904.13,131.44,5.00 904.37,133.49,5.00 904.58,135.55,5.00 904.75,137.61,5.00 904.91,139.67,5.00 905.03,141.74,5.00 905.13,143.80,5.00 905.20,145.87,5.00 905.24,147.96,5.00 905.25,151.97,5.00"/>
        <lane id="loop_e.489_1" index="1" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="894.46,103.56,5.01 895.28,106.19,5.01 895.86,108.13,5.01 896.40,110.08,5.01 896.92,112.02,5.01 897.41,113.98,5.00 897.88,115.95,5.00 898.32,117.92,5.00 898.74,119.90,5.00 899.12,121.89,5.00 899.48,123.87,5.00 899.82,125.86,5.00 900.13,127.86,5.00 900.41,129.86,5.00 900.66,131.86,5.00 900.89,133.87,5.00 901.09,135.88,5.00 901.26,137.89,5.00 901.42,139.90,5.00 901.54,141.93,5.00 901.63,143.94,5.00 901.70,145.96,5.00 901.74,147.99,5.00 901.75,151.98,5.00"/>
    </edge>
    <edge id="loop_e.49" from="loop_e.49" to="loop_e.98" priority="10" shape="498.93,0.00,24.34 510.00,0.00,24.03 515.00,0.00,23.87 525.00,0.00,23.52 535.00,0.00,23.13 547.83,0.00,22.57">
        <lane id="loop_e.49_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="498.93,-5.25,24.34 510.00,-5.25,24.03 515.00,-5.25,23.87 525.00,-5.25,23.52 535.00,-5.25,23.13 547.83,-5.25,22.57"/>
        <lane id="loop_e.49_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="498.93,-1.75,24.34 510.00,-1.75,24.03 515.00,-1.75,23.87 525.00,-1.75,23.52 535.00,-1.75,23.13 547.83,-1.75,22.57"/>
    </edge>
    <edge id="loop_e.538" from="loop_e.538" to="loop_e.587" priority="10">
        <lane id="loop_e.538_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="905.25,152.28,5.00 905.25,201.07,5.00"/>
        <lane id="loop_e.538_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="901.75,152.28,5.00 901.75,201.07,5.00"/>
    </edge>
    <edge id="loop_e.587" from="loop_e.587" to="loop_e.636" priority="10">
        <lane id="loop_e.587_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="905.25,201.07,5.00 905.25,250.00,5.00"/>
        <lane id="loop_e.587_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="901.75,201.07,5.00 901.75,250.00,5.00"/>
    </edge>
    <edge id="loop_e.636" from="loop_e.636" to="loop_e.685" priority="10">
        <lane id="loop_e.636_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="905.25,250.00,5.00 905.25,298.93,5.00"/>
        <lane id="loop_e.636_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="901.75,250.00,5.00 901.75,298.93,5.00"/>
    </edge>
    <edge id="loop_e.685" from="loop_e.685" to="loop_e.734" priority="10">
        <lane id="loop_e.685_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="905.25,298.93,5.00 905.25,347.72,5.00"/>
        <lane id="loop_e.685_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="901.75,298.93,5.00 901.75,347.72,5.00"/>
    </edge>
    <edge id="loop_e.734" from="loop_e.734" to="loop_e.783" priority="10" shape="900.00,347.87,5.00 899.99,352.00,5.00 899.95,353.99,5.00 899.88,355.99,5.00 899.79,357.98,5.00 899.67,359.98,5.00 899.52,361.97,5.00 899.35,363.96,5.00 899.15,365.94,5.00 898.92,367.93,5.00 898.67,369.91,5.00 898.40,371.89,5.00 898.09,373.86,5.00 897.76,375.83,5.00 897.40,377.79,5.00 897.02,379.75,5.00 896.61,381.71,5.00 896.18,383.66,5.00 895.71,385.60,5.00 895.23,387.54,5.01 894.71,389.46,5.01 894.18,391.39,5.01 893.61,393.30,5.01 892.75,396.05,5.01">
        <lane id="loop_e.734_0" index="0" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="905.25,348.03,5.00 905.24,352.04,5.00 905.20,354.13,5.00 905.13,356.20,5.00 905.03,358.26,5.00 904.91,360.33,5.00 904.75,362.39,5.00 904.58,364.45,5.00 904.37,366.51,5.00 904.13,368.56,5.00 903.88,370.59,5.00 903.59,372.65,5.00 903.27,374.70,5.00 902.93,376.74,5.00 902.56,378.76,5.00 902.17,380.79,5.00 901.74,382.81,5.00 901.29,384.84,5.00 900.81,386.85,5.00 900.31,388.86,5.01 899.78,390.84,5.01 899.23,392.84,5.01 898.63,394.84,5.01 897.80,397.48,5.01"/>
        <lane id="loop_e.734_1" index="1" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="901.75,348.02,5.00 901.74,352.01,5.00 901.70,354.04,5.00 901.63,356.06,5.00 901.54,358.07,5.00 901.42,360.10,5.00 901.26,362.11,5.00 901.09,364.12,5.00 900.89,366.13,5.00 900.66,368.14,5.00 900.41,370.14,5.00 900.13,372.14,5.00 899.82,374.14,5.00 899.48,376.13,5.00 899.12,378.11,5.00 898.74,380.10,5.00 898.32,382.08,5.00 897.88,384.05,5.00 897.41,386.02,5.00 896.92,387.98,5.01 896.40,389.92,5.01 895.86,391.87,5.01 895.28,393.81,5.01 894.46,396.44,5.01"/>
    </edge>
    <edge id="loop_e.783" from="loop_e.783" to="loop_e.832" priority="10" shape="892.75,396.05,5.01 891.77,399.00,5.02 891.10,400.89,5.02 890.42,402.76,5.03 889.70,404.62,5.03 888.96,406.48,5.04 888.20,408.32,5.04 887.41,410.16,5.05 886.59,411.98,5.05 885.76,413.79,5.06 884.90,415.60,5.07 884.01,417.39,5.07 883.10,419.16,5.08 882.17,420.93,5.09 881.21,422.68,5.10 880.24,424.42,5.11 879.23,426.15,5.12 878.21,427.86,5.14 877.16,429.56,5.15 876.09,431.25,5.16 875.00,432.92,5.18 873.88,434.58,5.19 872.74,436.22,5.21 871.59,437.84,5.23 870.47,439.37,5.25">
        <lane id="loop_e.783_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="897.69,397.84,5.01 896.74,400.69,5.02 896.04,402.66,5.02 895.34,404.60,5.03 894.59,406.54,5.03 893.83,408.45,5.04 893.04,410.36,5.04 892.22,412.27,5.05 891.37,414.15,5.05 890.52,416.01,5.06 889.62,417.90,5.07 888.70,419.76,5.07 887.76,421.58,5.08 886.80,423.41,5.09 885.80,425.22,5.10 884.80,427.02,5.11 883.75,428.82,5.12 882.70,430.58,5.14 881.61,432.34,5.15 880.51,434.09,5.16 879.37,435.82,5.18 878.21,437.55,5.19 877.04,439.24,5.21 875.85,440.91,5.23 874.79,442.35,5.25"/>
        <lane id="loop_e.783_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="894.37,396.74,5.01 893.43,399.56,5.02 892.75,401.48,5.02 892.06,403.37,5.03 891.33,405.26,5.03 890.58,407.14,5.04 889.81,409.00,5.04 889.01,410.86,5.05 888.18,412.70,5.05 887.35,414.53,5.06 886.47,416.37,5.07 885.57,418.18,5.07 884.65,419.97,5.08 883.71,421.76,5.09 882.74,423.53,5.10 881.76,425.29,5.11 880.74,427.04,5.12 879.71,428.77,5.14 878.64,430.49,5.15 877.56,432.20,5.16 876.46,433.89,5.18 875.32,435.57,5.19 874.17,437.23,5.21 873.01,438.86,5.23 871.97,440.29,5.25"/>
    </edge>
    <edge id="loop_e.832" from="loop_e.832" to="loop_e.881" priority="10" shape="870.47,439.37,5.25 869.20,441.05,5.27 867.98,442.63,5.29 866.74,444.19,5.31 865.47,445.74,5.34 864.19,447.26,5.36 862.89,448.78,5.39 861.56,450.27,5.41 860.22,451.75,5.44 858.85,453.20,5.47 857.47,454.64,5.50 856.07,456.07,5.54 854.64,457.47,5.57 853.20,458.85,5.60 851.75,460.22,5.64 850.27,461.56,5.68 848.78,462.89,5.72 847.26,464.19,5.76 845.74,465.48,5.80 844.19,466.74,5.85 842.63,467.98,5.89 841.05,469.20,5.94 839.46,470.41,5.99 837.84,471.59,6.04 835.48,473.26,6.12">
        <lane id="loop_e.832_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="874.57,442.65,5.25 873.37,444.24,5.27 872.11,445.87,5.29 870.83,447.49,5.31 869.51,449.09,5.34 868.19,450.66,5.36 866.84,452.23,5.39 865.46,453.78,5.41 864.07,455.31,5.44 862.65,456.82,5.47 861.24,458.29,5.50 859.78,459.78,5.54 858.29,461.24,5.57 856.82,462.65,5.60 855.31,464.07,5.64 853.78,465.46,5.68 852.23,466.84,5.72 850.66,468.19,5.76 849.09,469.52,5.80 847.48,470.83,5.85 845.87,472.11,5.89 844.24,473.37,5.94 842.60,474.62,5.99 840.90,475.86,6.04 838.63,477.46,6.12"/>
        <lane id="loop_e.832_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="871.78,440.54,5.25 870.59,442.11,5.27 869.36,443.71,5.29 868.10,445.29,5.31 866.82,446.86,5.34 865.52,448.39,5.36 864.21,449.93,5.39 862.86,451.44,5.41 861.50,452.94,5.44 860.12,454.41,5.47 858.73,455.86,5.50 857.31,457.31,5.54 855.86,458.73,5.57 854.41,460.12,5.60 852.94,461.50,5.64 851.44,462.86,5.68 849.93,464.21,5.72 848.39,465.52,5.76 846.86,466.83,5.80 845.29,468.10,5.85 843.71,469.36,5.89 842.11,470.59,5.94 840.51,471.81,5.99 838.86,473.01,6.04 836.61,474.61,6.12"/>
    </edge>
    <edge id="loop_e.881" from="loop_e.881" to="loop_e.930" priority="10" shape="835.48,473.26,6.12 832.92,475.00,6.20 831.25,476.09,6.26 829.56,477.16,6.32 827.86,478.21,6.38 826.15,479.23,6.44 824.42,480.23,6.50 822.68,481.21,6.57 820.93,482.17,6.64 819.16,483.10,6.70 817.39,484.01,6.78 815.60,484.90,6.85 813.80,485.76,6.92 811.98,486.60,7.00 810.16,487.41,7.07 808.32,488.20,7.15 806.48,488.96,7.23 804.62,489.70,7.31 802.76,490.42,7.40 800.89,491.10,7.48 799.00,491.77,7.57 797.11,492.41,7.66 795.21,493.02,7.75 793.30,493.61,7.84 791.51,494.14,7.93">
        <lane id="loop_e.881_0" index="0" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="838.31,477.68,6.12 835.84,479.36,6.20 834.09,480.51,6.26 832.34,481.61,6.32 830.58,482.70,6.38 828.81,483.76,6.44 827.02,484.79,6.50 825.23,485.80,6.57 823.41,486.80,6.64 821.58,487.76,6.70 819.76,488.70,6.78 817.90,489.62,6.85 816.03,490.51,6.92 814.15,491.38,7.00 812.26,492.22,7.07 810.36,493.04,7.15 808.45,493.83,7.23 806.54,494.59,7.31 804.60,495.34,7.40 802.66,496.04,7.48 800.72,496.73,7.57 798.75,497.40,7.66 796.79,498.03,7.75 794.82,498.63,7.84 793.14,499.13,7.92"/>
        <lane id="loop_e.881_1" index="1" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="836.35,474.79,6.12 833.89,476.45,6.20 832.20,477.56,6.26 830.49,478.64,6.32 828.77,479.71,6.38 827.04,480.74,6.44 825.29,481.75,6.50 823.53,482.74,6.57 821.76,483.71,6.64 819.97,484.65,6.70 818.18,485.57,6.78 816.37,486.47,6.85 814.54,487.34,6.92 812.70,488.19,7.00 810.86,489.01,7.07 809.00,489.81,7.15 807.14,490.58,7.23 805.26,491.33,7.31 803.37,492.06,7.40 801.48,492.75,7.48 799.57,493.42,7.57 797.66,494.07,7.66 795.74,494.69,7.75 793.81,495.28,7.84 792.15,495.78,7.92"/>
    </edge>
    <edge id="loop_e.930" from="loop_e.930" to="loop_e.979" priority="10" shape="791.51,494.14,7.93 789.46,494.72,8.03 787.54,495.23,8.12 785.60,495.71,8.22 783.66,496.17,8.32 781.71,496.61,8.42 779.75,497.02,8.52 777.79,497.40,8.62 775.83,497.76,8.73 773.86,498.09,8.83 771.89,498.40,8.94 769.91,498.67,9.05 767.93,498.92,9.16 765.94,499.15,9.27 763.96,499.35,9.38 761.97,499.52,9.49 759.98,499.67,9.60 757.98,499.79,9.72 755.99,499.88,9.83 753.99,499.95,9.95 752.00,499.99,10.07 750.00,500.00,10.18 743.20,500.00,10.59">
        <lane id="loop_e.930_0" index="0" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="792.80,499.23,7.94 790.85,499.78,8.03 788.84,500.32,8.12 786.84,500.81,8.22 784.84,501.28,8.32 782.83,501.74,8.42 780.79,502.17,8.52 778.76,502.56,8.62 776.74,502.93,8.73 774.70,503.27,8.83 772.65,503.59,8.94 770.59,503.88,9.05 768.56,504.13,9.16 766.51,504.37,9.27 764.45,504.58,9.38 762.39,504.75,9.49 760.33,504.91,9.60 758.26,505.03,9.72 756.20,505.13,9.83 754.13,505.20,9.95 752.07,505.24,10.07 750.01,505.25,10.18 743.20,505.25,10.59"/>
        <lane id="loop_e.930_1" index="1" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="791.84,495.86,7.94 789.92,496.41,8.03 787.97,496.93,8.12 786.01,497.41,8.22 784.05,497.87,8.32 782.08,498.32,8.42 780.10,498.74,8.52 778.11,499.12,8.62 776.13,499.48,8.73 774.14,499.82,8.83 772.14,500.13,8.94 770.14,500.41,9.05 768.14,500.66,9.16 766.13,500.89,9.27 764.12,501.09,9.38 762.11,501.26,9.49 760.10,501.42,9.60 758.07,501.54,9.72 756.06,501.63,9.83 754.04,501.70,9.95 752.02,501.74,10.07 750.00,501.75,10.18 743.20,501.75,10.59"/>
    </edge>
    <edge id="loop_e.979" from="loop_e.979" to="loop_e.1028" priority="10" shape="743.20,500.00,10.59 720.00,500.00,12.04 694.36,500.00,13.71">
        <lane id="loop_e.979_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="743.20,505.25,10.59 720.00,505.25,12.04 694.36,505.25,13.71"/>
        <lane id="loop_e.979_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="743.20,501.75,10.59 720.00,501.75,12.04 694.36,501.75,13.71"/>
    </edge>
    <edge id="loop_e.98" from="loop_e.98" to="loop_e.147" priority="10" shape="547.83,0.00,22.57 560.00,0.00,22.00 570.00,0.00,21.49 585.00,0.00,20.68 596.70,0.00,20.01">
        <lane id="loop_e.98_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="547.83,-5.25,22.57 560.00,-5.25,22.00 570.00,-5.25,21.49 585.00,-5.25,20.68 596.70,-5.25,20.01"/>
        <lane id="loop_e.98_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="547.83,-1.75,22.57 560.00,-1.75,22.00 570.00,-1.75,21.49 585.00,-1.75,20.68 596.70,-1.75,20.01"/>
    </edge>
    <edge id="loop_w" from="N" to="loop_w.49" priority="10" shape="450.00,500.00,25.00 435.00,500.00,25.06 425.00,500.00,25.18 415.00,500.00,25.34 410.00,500.00,25.45 401.07,500.00,25.66">
        <lane id="loop_w_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="438.50,505.25,25.05 435.00,505.25,25.06 425.00,505.25,25.18 415.00,505.25,25.34 410.00,505.25,25.45 401.07,505.25,25.66"/>
        <lane id="loop_w_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="438.50,501.75,25.05 435.00,501.75,25.06 425.00,501.75,25.18 415.00,501.75,25.34 410.00,501.75,25.45 401.07,501.75,25.66"/>
    </edge>
    <edge id="loop_w.1028" from="loop_w.1028" to="loop_w.1077" priority="10">
        <lane id="loop_w.1028_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="205.64,-5.25,36.29 254.46,-5.25,33.05"/>
        <lane id="loop_w.1028_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="205.64,-1.75,36.29 254.46,-1.75,33.05"/>
    </edge>
    <edge id="loop_w.1077" from="loop_w.1077" to="loop_w.1125" priority="10" shape="254.46,0.00,33.05 280.00,0.00,31.41 290.00,0.00,30.79 303.30,0.00,29.99">
        <lane id="loop_w.1077_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="254.46,-5.25,33.05 280.00,-5.25,31.41 290.00,-5.25,30.79 303.30,-5.25,29.99"/>
        <lane id="loop_w.1077_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="254.46,-1.75,33.05 280.00,-1.75,31.41 290.00,-1.75,30.79 303.30,-1.75,29.99"/>
    </edge>
    <edge id="loop_w.1125" from="loop_w.1125" to="loop_w.1174" priority="10" shape="303.30,0.00,29.99 315.00,0.00,29.32 330.00,0.00,28.51 340.00,0.00,28.00 352.17,0.00,27.43">
        <lane id="loop_w.1125_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,-5.25,29.99 315.00,-5.25,29.32 330.00,-5.25,28.51 340.00,-5.25,28.00 352.17,-5.25,27.43"/>
        <lane id="loop_w.1125_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,-1.75,29.99 315.00,-1.75,29.32 330.00,-1.75,28.51 340.00,-1.75,28.00 352.17,-1.75,27.43"/>
    </edge>
    <edge id="loop_w.1174" from="loop_w.1174" to="loop_w.1223" priority="10" shape="352.17,0.00,27.43 365.00,0.00,26.87 375.00,0.00,26.48 385.00,0.00,26.13 390.00,0.00,25.97 401.07,0.00,25.66">
        <lane id="loop_w.1174_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="352.17,-5.25,27.43 365.00,-5.25,26.87 375.00,-5.25,26.48 385.00,-5.25,26.13 390.00,-5.25,25.97 401.07,-5.25,25.66"/>
        <lane id="loop_w.1174_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="352.17,-1.75,27.43 365.00,-1.75,26.87 375.00,-1.75,26.48 385.00,-1.75,26.13 390.00,-1.75,25.97 401.07,-1.75,25.66"/>
    </edge>
    <edge id="loop_w.1223" from="loop_w.1223" to="S" priority="10" shape="401.07,0.00,25.66 410.00,0.00,25.45 415.00,0.00,25.34 425.00,0.00,25.18 435.00,0.00,25.06 450.00,0.00,25.00">
        <lane id="loop_w.1223_0" index="0" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="401.07,-5.25,25.66 410.00,-5.25,25.45 415.00,-5.25,25.34 425.00,-5.25,25.18 435.00,-5.25,25.06 438.50,-5.25,25.05"/>
        <lane id="loop_w.1223_1" index="1" allow="passenger" speed="22.22" length="37.44" width="3.50" shape="401.07,-1.75,25.66 410.00,-1.75,25.45 415.00,-1.75,25.34 425.00,-1.75,25.18 435.00,-1.75,25.06 438.50,-1.75,25.05"/>
    </edge>
    <edge id="loop_w.147" from="loop_w.147" to="loop_w.196" priority="10" shape="303.30,500.00,29.99 290.00,500.00,30.79 280.00,500.00,31.41 254.46,500.00,33.05">
        <lane id="loop_w.147_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,505.25,29.99 290.00,505.25,30.79 280.00,505.25,31.41 254.46,505.25,33.05"/>
        <lane id="loop_w.147_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="303.30,501.75,29.99 290.00,501.75,30.79 280.00,501.75,31.41 254.46,501.75,33.05"/>
    </edge>
    <edge id="loop_w.196" from="loop_w.196" to="loop_w.245" priority="10">
        <lane id="loop_w.196_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="254.46,505.25,33.05 205.64,505.25,36.29"/>
        <lane id="loop_w.196_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="254.46,501.75,33.05 205.64,501.75,36.29"/>
    </edge>
    <edge id="loop_w.245" from="loop_w.245" to="loop_w.294" priority="10" shape="205.64,500.00,36.29 180.00,500.00,37.96 156.80,500.00,39.41">
        <lane id="loop_w.245_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="205.64,505.25,36.29 180.00,505.25,37.96 156.80,505.25,39.41"/>
        <lane id="loop_w.245_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="205.64,501.75,36.29 180.00,501.75,37.96 156.80,501.75,39.41"/>
    </edge>
    <edge id="loop_w.294" from="loop_w.294" to="loop_w.343" priority="10" shape="156.80,500.00,39.41 150.00,500.00,39.82 148.00,499.99,39.93 146.01,499.95,40.05 144.01,499.88,40.17 142.02,499.79,40.28 140.02,499.67,40.40 138.03,499.52,40.51 136.04,499.35,40.62 134.06,499.15,40.73 132.07,498.92,40.84 130.09,498.67,40.95 128.11,498.40,41.06 126.14,498.09,41.17 124.17,497.76,41.27 122.21,497.40,41.38 120.25,497.02,41.48 118.29,496.61,41.58 116.34,496.17,41.68 114.40,495.71,41.78 112.46,495.23,41.88 110.54,494.72,41.97 108.49,494.14,42.07">
        <lane id="loop_w.294_0" index="0" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="156.80,505.25,39.41 149.99,505.25,39.82 147.93,505.24,39.93 145.87,505.20,40.05 143.80,505.13,40.17 141.74,505.03,40.28 139.67,504.91,40.40 137.61,504.75,40.51 135.55,504.58,40.62 133.49,504.37,40.73 131.44,504.13,40.84 129.41,503.88,40.95 127.35,503.59,41.06 125.30,503.27,41.17 123.26,502.93,41.27 121.24,502.56,41.38 119.21,502.17,41.48 117.17,501.74,41.58 115.16,501.28,41.68 113.16,500.81,41.78 111.16,500.32,41.88 109.15,499.78,41.97 107.20,499.23,42.06"/>
        <lane id="loop_w.294_1" index="1" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="156.80,501.75,39.41 150.00,501.75,39.82 147.98,501.74,39.93 145.96,501.70,40.05 143.94,501.63,40.17 141.93,501.54,40.28 139.90,501.42,40.40 137.89,501.26,40.51 135.88,501.09,40.62 133.87,500.89,40.73 131.86,500.66,40.84 129.86,500.41,40.95 127.86,500.13,41.06 125.86,499.82,41.17 123.87,499.48,41.27 121.89,499.12,41.38 119.90,498.74,41.48 117.92,498.32,41.58 115.95,497.87,41.68 113.99,497.41,41.78 112.03,496.93,41.88 110.08,496.41,41.97 108.16,495.86,42.06"/>
    </edge>
    <edge id="loop_w.343" from="loop_w.343" to="loop_w.391" priority="10" shape="108.49,494.14,42.07 106.70,493.61,42.16 104.79,493.02,42.25 102.89,492.41,42.34 101.00,491.77,42.43 99.11,491.10,42.52 97.24,490.42,42.60 95.38,489.70,42.69 93.52,488.96,42.77 91.68,488.20,42.85 89.84,487.41,42.93 88.02,486.60,43.00 86.20,485.76,43.08 84.40,484.90,43.15 82.61,484.01,43.22 80.84,483.10,43.30 79.07,482.17,43.36 77.32,481.21,43.43 75.58,480.23,43.50 73.85,479.23,43.56 72.14,478.21,43.62 70.44,477.16,43.68 68.75,476.09,43.74 67.08,475.00,43.80 64.52,473.26,43.88">
        <lane id="loop_w.343_0" index="0" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="106.86,499.13,42.08 105.18,498.63,42.16 103.21,498.03,42.25 101.25,497.40,42.34 99.28,496.73,42.43 97.34,496.04,42.52 95.40,495.34,42.60 93.46,494.59,42.69 91.55,493.83,42.77 89.64,493.04,42.85 87.74,492.22,42.93 85.85,491.38,43.00 83.97,490.51,43.08 82.10,489.62,43.15 80.24,488.70,43.22 78.42,487.76,43.30 76.59,486.80,43.36 74.77,485.80,43.43 72.98,484.79,43.50 71.19,483.76,43.56 69.42,482.70,43.62 67.66,481.61,43.68 65.91,480.51,43.74 64.16,479.36,43.80 61.69,477.68,43.88"/>
        <lane id="loop_w.343_1" index="1" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="107.85,495.78,42.08 106.19,495.28,42.16 104.26,494.69,42.25 102.34,494.07,42.34 100.43,493.42,42.43 98.52,492.75,42.52 96.63,492.06,42.60 94.74,491.33,42.69 92.86,490.58,42.77 91.00,489.81,42.85 89.14,489.01,42.93 87.30,488.19,43.00 85.46,487.34,43.08 83.63,486.47,43.15 81.82,485.57,43.22 80.03,484.65,43.30 78.24,483.71,43.36 76.47,482.74,43.43 74.71,481.75,43.50 72.96,480.74,43.56 71.23,479.71,43.62 69.51,478.64,43.68 67.80,477.56,43.74 66.11,476.45,43.80 63.65,474.79,43.88"/>
    </edge>
    <edge id="loop_w.391" from="loop_w.391" to="loop_w.440" priority="10" shape="64.52,473.26,43.88 62.16,471.59,43.96 60.54,470.41,44.01 58.95,469.20,44.06 57.37,467.98,44.11 55.81,466.74,44.15 54.26,465.48,44.20 52.74,464.19,44.24 51.22,462.89,44.28 49.73,461.56,44.32 48.25,460.22,44.36 46.79,458.85,44.40 45.36,457.47,44.43 43.93,456.07,44.46 42.53,454.64,44.50 41.15,453.20,44.53 39.78,451.75,44.56 38.44,450.27,44.59 37.11,448.78,44.61 35.81,447.26,44.64 34.52,445.74,44.66 33.26,444.19,44.69 32.02,442.63,44.71 30.80,441.05,44.73 29.53,439.37,44.75">
        <lane id="loop_w.391_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="61.37,477.46,43.88 59.10,475.86,43.96 57.40,474.62,44.01 55.76,473.37,44.06 54.13,472.11,44.11 52.52,470.83,44.15 50.91,469.52,44.20 49.34,468.19,44.24 47.77,466.84,44.28 46.22,465.46,44.32 44.69,464.08,44.36 43.17,462.65,44.40 41.70,461.23,44.43 40.22,459.78,44.46 38.76,458.29,44.50 37.35,456.82,44.53 35.93,455.31,44.56 34.54,453.78,44.59 33.16,452.23,44.61 31.81,450.66,44.64 30.48,449.09,44.66 29.17,447.48,44.69 27.89,445.87,44.71 26.63,444.24,44.73 25.43,442.65,44.75"/>
        <lane id="loop_w.391_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="63.39,474.61,43.88 61.14,473.01,43.96 59.49,471.81,44.01 57.89,470.59,44.06 56.29,469.36,44.11 54.71,468.10,44.15 53.14,466.83,44.20 51.61,465.52,44.24 50.07,464.21,44.28 48.56,462.86,44.32 47.06,461.51,44.36 45.58,460.12,44.40 44.14,458.72,44.43 42.69,457.31,44.46 41.27,455.86,44.50 39.88,454.41,44.53 38.50,452.94,44.56 37.14,451.44,44.59 35.79,449.93,44.61 34.48,448.39,44.64 33.17,446.86,44.66 31.90,445.29,44.69 30.64,443.71,44.71 29.41,442.11,44.73 28.22,440.54,44.75"/>
    </edge>
    <edge id="loop_w.440" from="loop_w.440" to="loop_w.489" priority="10" shape="29.53,439.37,44.75 28.41,437.84,44.77 27.26,436.22,44.79 26.12,434.58,44.81 25.00,432.92,44.82 23.91,431.25,44.84 22.84,429.56,44.85 21.79,427.86,44.86 20.77,426.15,44.88 19.76,424.42,44.89 18.79,422.68,44.90 17.83,420.93,44.91 16.90,419.16,44.92 15.99,417.39,44.93 15.10,415.60,44.93 14.24,413.79,44.94 13.40,411.98,44.95 12.59,410.16,44.95 11.80,408.32,44.96 11.04,406.48,44.96 10.30,404.62,44.97 9.58,402.76,44.97 8.90,400.89,44.98 8.23,399.00,44.98 7.25,396.05,44.98">
        <lane id="loop_w.440_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="25.21,442.35,44.75 24.15,440.91,44.77 22.96,439.24,44.79 21.79,437.55,44.81 20.63,435.82,44.82 19.49,434.09,44.84 18.39,432.34,44.85 17.30,430.58,44.86 16.25,428.82,44.88 15.20,427.02,44.89 14.20,425.22,44.90 13.20,423.41,44.91 12.24,421.58,44.92 11.30,419.76,44.93 10.38,417.90,44.93 9.49,416.02,44.94 8.62,414.15,44.95 7.78,412.26,44.95 6.96,410.36,44.96 6.17,408.45,44.96 5.41,406.54,44.97 4.66,404.60,44.97 3.96,402.66,44.98 3.26,400.69,44.98 2.31,397.84,44.98"/>
        <lane id="loop_w.440_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="28.03,440.29,44.75 26.99,438.86,44.77 25.83,437.23,44.79 24.68,435.57,44.81 23.54,433.89,44.82 22.44,432.20,44.84 21.36,430.49,44.85 20.29,428.77,44.86 19.26,427.04,44.88 18.24,425.29,44.89 17.26,423.53,44.90 16.29,421.76,44.91 15.35,419.97,44.92 14.43,418.18,44.93 13.53,416.37,44.93 12.66,414.53,44.94 11.81,412.70,44.95 10.99,410.86,44.95 10.19,409.00,44.96 9.42,407.14,44.96 8.67,405.26,44.97 7.94,403.37,44.97 7.25,401.48,44.98 6.57,399.56,44.98 5.63,396.74,44.98"/>
    </edge>
    <edge id="loop_w.489" from="loop_w.489" to="loop_w.538" priority="10" shape="7.25,396.05,44.98 6.39,393.30,44.99 5.82,391.39,44.99 5.28,389.46,44.99 4.77,387.54,44.99 4.29,385.60,45.00 3.82,383.66,45.00 3.39,381.71,45.00 2.98,379.75,45.00 2.60,377.79,45.00 2.24,375.83,45.00 1.91,373.86,45.00 1.60,371.89,45.00 1.33,369.91,45.00 1.08,367.93,45.00 0.85,365.94,45.00 0.65,363.96,45.00 0.48,361.97,45.00 0.33,359.98,45.00 0.21,357.98,45.00 0.12,355.99,45.00 0.05,353.99,45.00 0.01,352.00,45.00 0.00,347.87,45.00">
        <lane id="loop_w.489_0" index="0" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="2.20,397.48,44.98 1.37,394.84,44.99 0.78,392.85,44.99 0.21,390.84,44.99 -0.32,388.84,44.99 -0.81,386.85,45.00 -1.29,384.84,45.00 -1.74,382.81,45.00 -2.17,380.79,45.00 -2.56,378.76,45.00 -2.93,376.74,45.00 -3.27,374.70,45.00 -3.59,372.65,45.00 -3.88,370.59,45.00 -4.13,368.56,45.00 -4.37,366.51,45.00 -4.58,364.45,45.00 -4.75,362.39,45.00 -4.91,360.33,45.00 -5.03,358.26,45.00 -5.13,356.20,45.00 -5.20,354.13,45.00 -5.24,352.04,45.00 -5.25,348.03,45.00"/>
        <lane id="loop_w.489_1" index="1" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="5.54,396.44,44.98 4.72,393.81,44.99 4.14,391.88,44.99 3.59,389.92,44.99 3.07,387.97,44.99 2.59,386.02,45.00 2.12,384.05,45.00 1.68,382.08,45.00 1.26,380.10,45.00 0.88,378.11,45.00 0.52,376.13,45.00 0.18,374.14,45.00 -0.13,372.14,45.00 -0.41,370.14,45.00 -0.66,368.14,45.00 -0.89,366.13,45.00 -1.09,364.12,45.00 -1.26,362.11,45.00 -1.42,360.10,45.00 -1.54,358.07,45.00 -1.63,356.06,45.00 -1.70,354.04,45.00 -1.74,352.01,45.00 -1.75,348.02,45.00"/>
    </edge>
    <edge id="loop_w.49" from="loop_w.49" to="loop_w.98" priority="10" shape="401.07,500.00,25.66 390.00,500.00,25.97 385.00,500.00,26.13 375.00,500.00,26.48 365.00,500.00,26.87 352.17,500.00,27.43">
        <lane id="loop_w.49_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="401.07,505.25,25.66 390.00,505.25,25.97 385.00,505.25,26.13 375.00,505.25,26.48 365.00,505.25,26.87 352.17,505.25,27.43"/>
        <lane id="loop_w.49_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="401.07,501.75,25.66 390.00,501.75,25.97 385.00,501.75,26.13 375.00,501.75,26.48 365.00,501.75,26.87 352.17,501.75,27.43"/>
    </edge>
    <edge id="loop_w.538" from="loop_w.538" to="loop_w.587" priority="10">
        <lane id="loop_w.538_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="-5.25,347.72,45.00 -5.25,298.93,45.00"/>
        <lane id="loop_w.538_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="-1.75,347.72,45.00 -1.75,298.93,45.00"/>
    </edge>
    <edge id="loop_w.587" from="loop_w.587" to="loop_w.636" priority="10">
        <lane id="loop_w.587_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="-5.25,298.93,45.00 -5.25,250.00,45.00"/>
        <lane id="loop_w.587_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="-1.75,298.93,45.00 -1.75,250.00,45.00"/>
    </edge>
    <edge id="loop_w.636" from="loop_w.636" to="loop_w.685" priority="10">
        <lane id="loop_w.636_0" index="0" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="-5.25,250.00,45.00 -5.25,201.07,45.00"/>
        <lane id="loop_w.636_1" index="1" allow="passenger" speed="22.22" length="48.93" width="3.50" shape="-1.75,250.00,45.00 -1.75,201.07,45.00"/>
    </edge>
    <edge id="loop_w.685" from="loop_w.685" to="loop_w.734" priority="10">
        <lane id="loop_w.685_0" index="0" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="-5.25,201.07,45.00 -5.25,152.28,45.00"/>
        <lane id="loop_w.685_1" index="1" allow="passenger" speed="22.22" length="48.79" width="3.50" shape="-1.75,201.07,45.00 -1.75,152.28,45.00"/>
    </edge>
    <edge id="loop_w.734" from="loop_w.734" to="loop_w.783" priority="10" shape="0.00,152.13,45.00 0.01,148.00,45.00 0.05,146.01,45.00 0.12,144.01,45.00 0.21,142.02,45.00 0.33,140.02,45.00 0.48,138.03,45.00 0.65,136.04,45.00 0.85,134.06,45.00 1.08,132.07,45.00 1.33,130.09,45.00 1.60,128.11,45.00 1.91,126.14,45.00 2.24,124.17,45.00 2.60,122.21,45.00 2.98,120.25,45.00 3.39,118.29,45.00 3.82,116.34,45.00 4.29,114.40,45.00 4.77,112.46,44.99 5.28,110.54,44.99 5.82,108.61,44.99 6.39,106.70,44.99 7.25,103.95,44.98">
        <lane id="loop_w.734_0" index="0" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="-5.25,151.97,45.00 -5.24,147.96,45.00 -5.20,145.87,45.00 -5.13,143.80,45.00 -5.03,141.74,45.00 -4.91,139.67,45.00 -4.75,137.61,45.00 -4.58,135.55,45.00 -4.37,133.49,45.00 -4.13,131.44,45.00 -3.88,129.41,45.00 -3.59,127.35,45.00 -3.27,125.30,45.00 -2.93,123.26,45.00 -2.56,121.24,45.00 -2.17,119.21,45.00 -1.74,117.19,45.00 -1.29,115.16,45.00 -0.81,113.15,45.00 -0.32,111.16,44.99 0.21,109.16,44.99 0.78,107.15,44.99 1.37,105.16,44.99 2.20,102.52,44.98"/>
        <lane id="loop_w.734_1" index="1" allow="passenger" speed="22.22" length="49.70" width="3.50" shape="-1.75,151.98,45.00 -1.74,147.99,45.00 -1.70,145.96,45.00 -1.63,143.94,45.00 -1.54,141.93,45.00 -1.42,139.90,45.00 -1.26,137.89,45.00 -1.09,135.88,45.00 -0.89,133.87,45.00 -0.66,131.86,45.00 -0.41,129.86,45.00 -0.13,127.86,45.00 0.18,125.86,45.00 0.52,123.87,45.00 0.88,121.89,45.00 1.26,119.90,45.00 1.68,117.92,45.00 2.12,115.95,45.00 2.59,113.98,45.00 3.07,112.03,44.99 3.59,110.08,44.99 4.14,108.12,44.99 4.72,106.19,44.99 5.54,103.56,44.98"/>
    </edge>
    <edge id="loop_w.783" from="loop_w.783" to="loop_w.832" priority="10" shape="7.25,103.95,44.98 8.23,101.00,44.98 8.90,99.11,44.98 9.58,97.24,44.97 10.30,95.38,44.97 11.04,93.52,44.96 11.80,91.68,44.96 12.59,89.84,44.95 13.40,88.02,44.95 14.24,86.20,44.94 15.10,84.40,44.93 15.99,82.61,44.93 16.90,80.84,44.92 17.83,79.07,44.91 18.79,77.32,44.90 19.76,75.58,44.89 20.77,73.85,44.88 21.79,72.14,44.86 22.84,70.44,44.85 23.91,68.75,44.84 25.00,67.08,44.82 26.12,65.42,44.81 27.26,63.78,44.79 28.41,62.16,44.77 29.53,60.63,44.75">
        <lane id="loop_w.783_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="2.31,102.16,44.98 3.26,99.31,44.98 3.96,97.34,44.98 4.66,95.40,44.97 5.41,93.46,44.97 6.17,91.55,44.96 6.96,89.64,44.96 7.78,87.74,44.95 8.62,85.85,44.95 9.49,83.97,44.94 10.38,82.10,44.93 11.30,80.24,44.93 12.24,78.42,44.92 13.20,76.59,44.91 14.20,74.78,44.90 15.20,72.98,44.89 16.25,71.18,44.88 17.30,69.42,44.86 18.39,67.66,44.85 19.49,65.91,44.84 20.63,64.18,44.82 21.79,62.45,44.81 22.96,60.76,44.79 24.15,59.09,44.77 25.21,57.65,44.75"/>
        <lane id="loop_w.783_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="5.63,103.26,44.98 6.57,100.44,44.98 7.25,98.52,44.98 7.94,96.63,44.97 8.67,94.74,44.97 9.42,92.86,44.96 10.19,91.00,44.96 10.99,89.14,44.95 11.81,87.30,44.95 12.66,85.46,44.94 13.53,83.63,44.93 14.43,81.82,44.93 15.35,80.03,44.92 16.29,78.24,44.91 17.26,76.47,44.90 18.24,74.71,44.89 19.26,72.96,44.88 20.29,71.23,44.86 21.36,69.51,44.85 22.44,67.80,44.84 23.54,66.11,44.82 24.68,64.43,44.81 25.83,62.77,44.79 26.99,61.14,44.77 28.03,59.71,44.75"/>
    </edge>
    <edge id="loop_w.832" from="loop_w.832" to="loop_w.881" priority="10" shape="29.53,60.63,44.75 30.80,58.95,44.73 32.02,57.37,44.71 33.26,55.81,44.69 34.52,54.26,44.66 35.81,52.74,44.64 37.11,51.22,44.61 38.44,49.73,44.59 39.78,48.25,44.56 41.15,46.79,44.53 42.53,45.36,44.50 43.93,43.93,44.46 45.36,42.53,44.43 46.79,41.15,44.40 48.25,39.78,44.36 49.73,38.44,44.32 51.22,37.11,44.28 52.74,35.81,44.24 54.26,34.52,44.20 55.81,33.26,44.15 57.37,32.02,44.11 58.95,30.80,44.06 60.54,29.59,44.01 62.16,28.41,43.96 64.52,26.74,43.88">
        <lane id="loop_w.832_0" index="0" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="25.43,57.35,44.75 26.63,55.76,44.73 27.89,54.13,44.71 29.17,52.52,44.69 30.48,50.91,44.66 31.81,49.34,44.64 33.16,47.77,44.61 34.54,46.22,44.59 35.92,44.69,44.56 37.35,43.17,44.53 38.77,41.70,44.50 40.22,40.22,44.46 41.70,38.77,44.43 43.17,37.35,44.40 44.69,35.92,44.36 46.22,34.54,44.32 47.77,33.16,44.28 49.34,31.81,44.24 50.91,30.48,44.20 52.52,29.17,44.15 54.13,27.89,44.11 55.76,26.63,44.06 57.40,25.38,44.01 59.10,24.14,43.96 61.37,22.54,43.88"/>
        <lane id="loop_w.832_1" index="1" allow="passenger" speed="22.22" length="49.73" width="3.50" shape="28.22,59.46,44.75 29.41,57.89,44.73 30.64,56.29,44.71 31.90,54.71,44.69 33.17,53.14,44.66 34.48,51.61,44.64 35.79,50.07,44.61 37.14,48.56,44.59 38.49,47.06,44.56 39.88,45.58,44.53 41.28,44.14,44.50 42.69,42.69,44.46 44.14,41.28,44.43 45.58,39.88,44.40 47.06,38.49,44.36 48.56,37.14,44.32 50.07,35.79,44.28 51.61,34.48,44.24 53.14,33.17,44.20 54.71,31.90,44.15 56.29,30.64,44.11 57.89,29.41,44.06 59.49,28.19,44.01 61.14,26.99,43.96 63.39,25.39,43.88"/>
    </edge>
    <edge id="loop_w.881" from="loop_w.881" to="loop_w.930" priority="10" shape="64.52,26.74,43.88 67.08,25.00,43.80 68.75,23.91,43.74 70.44,22.84,43.68 72.14,21.79,43.62 73.85,20.77,43.56 75.58,19.76,43.50 77.32,18.79,43.43 79.07,17.83,43.36 80.84,16.90,43.30 82.61,15.99,43.22 84.40,15.10,43.15 86.20,14.24,43.08 88.02,13.40,43.00 89.84,12.59,42.93 91.68,11.80,42.85 93.52,11.04,42.77 95.38,10.30,42.69 97.24,9.58,42.60 99.11,8.90,42.52 101.00,8.23,42.43 102.89,7.59,42.34 104.79,6.98,42.25 106.70,6.39,42.16 108.49,5.86,42.07">
        <lane id="loop_w.881_0" index="0" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="61.69,22.32,43.88 64.16,20.64,43.80 65.91,19.49,43.74 67.66,18.39,43.68 69.42,17.30,43.62 71.18,16.25,43.56 72.98,15.20,43.50 74.78,14.20,43.43 76.59,13.20,43.36 78.42,12.24,43.30 80.24,11.30,43.22 82.10,10.38,43.15 83.97,9.49,43.08 85.85,8.62,43.00 87.74,7.78,42.93 89.64,6.96,42.85 91.55,6.17,42.77 93.46,5.41,42.69 95.40,4.66,42.60 97.34,3.96,42.52 99.28,3.27,42.43 101.25,2.60,42.34 103.21,1.97,42.25 105.18,1.37,42.16 106.86,0.87,42.08"/>
        <lane id="loop_w.881_1" index="1" allow="passenger" speed="22.22" length="49.72" width="3.50" shape="63.65,25.21,43.88 66.11,23.55,43.80 67.80,22.44,43.74 69.51,21.36,43.68 71.23,20.29,43.62 72.96,19.26,43.56 74.71,18.24,43.50 76.47,17.26,43.43 78.24,16.29,43.36 80.03,15.35,43.30 81.82,14.43,43.22 83.63,13.53,43.15 85.46,12.66,43.08 87.30,11.81,43.00 89.14,10.99,42.93 91.00,10.19,42.85 92.86,9.42,42.77 94.74,8.67,42.69 96.63,7.94,42.60 98.52,7.25,42.52 100.43,6.58,42.43 102.34,5.93,42.34 104.26,5.31,42.25 106.19,4.72,42.16 107.85,4.22,42.08"/>
    </edge>
    <edge id="loop_w.930" from="loop_w.930" to="loop_w.979" priority="10" shape="108.49,5.86,42.07 110.54,5.28,41.97 112.46,4.77,41.88 114.40,4.29,41.78 116.34,3.82,41.68 118.29,3.39,41.58 120.25,2.98,41.48 122.21,2.60,41.38 124.17,2.24,41.27 126.14,1.91,41.17 128.11,1.60,41.06 130.09,1.33,40.95 132.07,1.08,40.84 134.06,0.85,40.73 136.04,0.65,40.62 138.03,0.48,40.51 140.02,0.33,40.40 142.02,0.21,40.28 144.01,0.12,40.17 146.01,0.05,40.05 148.00,0.01,39.93 150.00,0.00,39.82 156.80,0.00,39.41">
        <lane id="loop_w.930_0" index="0" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="107.20,0.77,42.06 109.15,0.22,41.97 111.16,-0.32,41.88 113.15,-0.81,41.78 115.16,-1.29,41.68 117.19,-1.74,41.58 119.21,-2.17,41.48 121.24,-2.56,41.38 123.26,-2.93,41.27 125.30,-3.27,41.17 127.35,-3.59,41.06 129.41,-3.88,40.95 131.44,-4.13,40.84 133.49,-4.37,40.73 135.55,-4.58,40.62 137.61,-4.75,40.51 139.67,-4.91,40.40 141.74,-5.03,40.28 143.80,-5.13,40.17 145.87,-5.20,40.05 147.93,-5.24,39.93 149.99,-5.25,39.82 156.80,-5.25,39.41"/>
        <lane id="loop_w.930_1" index="1" allow="passenger" speed="22.22" length="49.75" width="3.50" shape="108.16,4.14,42.06 110.08,3.59,41.97 112.03,3.07,41.88 113.98,2.59,41.78 115.95,2.12,41.68 117.92,1.68,41.58 119.90,1.26,41.48 121.89,0.88,41.38 123.87,0.52,41.27 125.86,0.18,41.17 127.86,-0.13,41.06 129.86,-0.41,40.95 131.86,-0.66,40.84 133.87,-0.89,40.73 135.88,-1.09,40.62 137.89,-1.26,40.51 139.90,-1.42,40.40 141.93,-1.54,40.28 143.94,-1.63,40.17 145.96,-1.70,40.05 147.98,-1.74,39.93 150.00,-1.75,39.82 156.80,-1.75,39.41"/>
    </edge>
    <edge id="loop_w.979" from="loop_w.979" to="loop_w.1028" priority="10" shape="156.80,0.00,39.41 180.00,0.00,37.96 205.64,0.00,36.29">
        <lane id="loop_w.979_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="156.80,-5.25,39.41 180.00,-5.25,37.96 205.64,-5.25,36.29"/>
        <lane id="loop_w.979_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="156.80,-1.75,39.41 180.00,-1.75,37.96 205.64,-1.75,36.29"/>
    </edge>
    <edge id="loop_w.98" from="loop_w.98" to="loop_w.147" priority="10" shape="352.17,500.00,27.43 340.00,500.00,28.00 330.00,500.00,28.51 315.00,500.00,29.32 303.30,500.00,29.99">
        <lane id="loop_w.98_0" index="0" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="352.17,505.25,27.43 340.00,505.25,28.00 330.00,505.25,28.51 315.00,505.25,29.32 303.30,505.25,29.99"/>
        <lane id="loop_w.98_1" index="1" allow="passenger" speed="22.22" length="48.94" width="3.50" shape="352.17,501.75,27.43 340.00,501.75,28.00 330.00,501.75,28.51 315.00,501.75,29.32 303.30,501.75,29.99"/>
    </edge>
    <edge id="ramp_n" from="T2" to="ramp_n.50" priority="3">
        <lane id="ramp_n_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="451.75,361.50,25.00 451.75,400.00,25.00"/>
    </edge>
    <edge id="ramp_n.100" from="ramp_n.100" to="N" priority="3">
        <lane id="ramp_n.100_0" index="0" allow="passenger" speed="13.89" length="35.00" width="3.50" shape="451.75,450.00,25.00 451.75,485.00,25.00"/>
    </edge>
    <edge id="ramp_n.50" from="ramp_n.50" to="ramp_n.100" priority="3">
        <lane id="ramp_n.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="451.75,400.00,25.00 451.75,450.00,25.00"/>
    </edge>
    <edge id="ramp_s" from="S" to="ramp_s.50" priority="3">
        <lane id="ramp_s_0" index="0" allow="passenger" speed="13.89" length="35.00" width="3.50" shape="451.75,15.00,25.00 451.75,50.00,25.00"/>
    </edge>
    <edge id="ramp_s.100" from="ramp_s.100" to="T1" priority="3">
        <lane id="ramp_s.100_0" index="0" allow="passenger" speed="13.89" length="38.50" width="3.50" shape="451.75,100.00,25.00 451.75,138.50,25.00"/>
    </edge>
    <edge id="ramp_s.50" from="ramp_s.50" to="ramp_s.100" priority="3">
        <lane id="ramp_s.50_0" index="0" allow="passenger" speed="13.89" length="50.00" width="3.50" shape="451.75,50.00,25.00 451.75,100.00,25.00"/>
    </edge>
    <edge id="town_e" from="T1" to="town_e.49" priority="3">
        <lane id="town_e_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="461.50,148.25,25.00 499.14,148.25,25.00"/>
    </edge>
    <edge id="town_e.147" from="town_e.147" to="town_e.197" priority="3" shape="596.74,152.66,25.00 597.07,152.93,25.00 598.31,154.44,25.00 599.24,156.17,25.00 599.81,158.05,25.00 600.00,160.00,25.00 600.00,200.86,25.00">
        <lane id="town_e.147_0" index="0" allow="passenger" speed="13.89" length="50.54" width="3.50" shape="597.96,151.40,25.00 598.31,151.69,25.00 599.77,153.46,25.00 600.86,155.50,25.00 601.53,157.71,25.00 601.75,159.91,25.00 601.75,200.86,25.00"/>
    </edge>
    <edge id="town_e.197" from="town_e.197" to="town_e.246" priority="3">
        <lane id="town_e.197_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="601.75,200.86,25.00 601.75,250.00,25.00"/>
    </edge>
    <edge id="town_e.246" from="town_e.246" to="town_e.295" priority="3">
        <lane id="town_e.246_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="601.75,250.00,25.00 601.75,299.14,25.00"/>
    </edge>
    <edge id="town_e.295" from="town_e.295" to="town_e.344" priority="3" shape="600.00,299.14,25.00 600.00,340.00,25.00 599.81,341.95,25.00 599.24,343.83,25.00 598.31,345.56,25.00 596.74,347.34,25.00">
        <lane id="town_e.295_0" index="0" allow="passenger" speed="13.89" length="49.70" width="3.50" shape="601.75,299.14,25.00 601.75,340.09,25.00 601.53,342.29,25.00 600.86,344.50,25.00 599.76,346.57,25.00 598.51,347.98,25.00"/>
    </edge>
    <edge id="town_e.344" from="town_e.344" to="town_e.393" priority="3" shape="596.74,347.34,25.00 593.83,349.24,25.00 591.95,349.81,25.00 590.00,350.00,25.00 548.27,350.00,25.00">
        <lane id="town_e.344_0" index="0" allow="passenger" speed="13.89" length="47.36" width="3.50" shape="595.37,350.33,25.00 594.58,350.84,25.00 592.29,351.53,25.00 590.09,351.75,25.00 548.27,351.75,25.00"/>
    </edge>
    <edge id="town_e.393" from="town_e.393" to="town_e.442" priority="3">
        <lane id="town_e.393_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="548.27,351.75,25.00 499.14,351.75,25.00"/>
    </edge>
    <edge id="town_e.442" from="town_e.442" to="T2" priority="3">
        <lane id="town_e.442_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="499.14,351.75,25.00 461.50,351.75,25.00"/>
    </edge>
    <edge id="town_e.49" from="town_e.49" to="town_e.98" priority="3">
        <lane id="town_e.49_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="499.14,148.25,25.00 548.27,148.25,25.00"/>
    </edge>
    <edge id="town_e.98" from="town_e.98" to="town_e.147" priority="3" shape="548.27,150.00,25.00 590.00,150.00,25.00 591.95,150.19,25.00 593.83,150.76,25.00 596.74,152.66,25.00">
        <lane id="town_e.98_0" index="0" allow="passenger" speed="13.89" length="47.50" width="3.50" shape="548.27,148.25,25.00 590.09,148.25,25.00 592.29,148.47,25.00 594.58,149.16,25.00 595.49,149.75,25.00"/>
    </edge>
    <edge id="town_w" from="T1" to="town_w.49" priority="3">
        <lane id="town_w_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="438.50,151.75,25.00 400.86,151.75,25.00"/>
    </edge>
    <edge id="town_w.147" from="town_w.147" to="town_w.197" priority="3" shape="303.26,152.66,25.00 301.68,154.44,25.00 300.76,156.17,25.00 300.19,158.05,25.00 300.00,160.00,25.00 300.00,200.86,25.00">
        <lane id="town_w.147_0" index="0" allow="passenger" speed="13.89" length="47.26" width="3.50" shape="304.18,154.27,25.00 303.13,155.45,25.00 302.39,156.84,25.00 301.91,158.39,25.00 301.75,160.09,25.00 301.75,200.86,25.00"/>
    </edge>
    <edge id="town_w.197" from="town_w.197" to="town_w.246" priority="3">
        <lane id="town_w.197_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="301.75,200.86,25.00 301.75,250.00,25.00"/>
    </edge>
    <edge id="town_w.246" from="town_w.246" to="town_w.295" priority="3">
        <lane id="town_w.246_0" index="0" allow="passenger" speed="13.89" length="49.14" width="3.50" shape="301.75,250.00,25.00 301.75,299.14,25.00"/>
    </edge>
    <edge id="town_w.295" from="town_w.295" to="town_w.344" priority="3" shape="300.00,299.14,25.00 300.00,340.00,25.00 300.19,341.95,25.00 300.76,343.83,25.00 301.68,345.56,25.00 302.93,347.07,25.00 303.26,347.34,25.00">
        <lane id="town_w.295_0" index="0" allow="passenger" speed="13.89" length="47.45" width="3.50" shape="301.75,299.14,25.00 301.75,339.91,25.00 301.91,341.61,25.00 302.39,343.16,25.00 303.14,344.58,25.00 304.26,345.92,25.00"/>
    </edge>
    <edge id="town_w.344" from="town_w.344" to="town_w.393" priority="3" shape="303.26,347.34,25.00 306.17,349.24,25.00 308.05,349.81,25.00 310.00,350.00,25.00 351.73,350.00,25.00">
        <lane id="town_w.344_0" index="0" allow="passenger" speed="13.89" length="45.08" width="3.50" shape="306.76,347.53,25.00 306.92,347.64,25.00 308.39,348.09,25.00 310.09,348.25,25.00 351.73,348.25,25.00"/>
    </edge>
    <edge id="town_w.393" from="town_w.393" to="town_w.442" priority="3">
        <lane id="town_w.393_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="351.73,348.25,25.00 400.86,348.25,25.00"/>
    </edge>
    <edge id="town_w.442" from="town_w.442" to="T2" priority="3">
        <lane id="town_w.442_0" index="0" allow="passenger" speed="13.89" length="37.64" width="3.50" shape="400.86,348.25,25.00 438.50,348.25,25.00"/>
    </edge>
    <edge id="town_w.49" from="town_w.49" to="town_w.98" priority="3">
        <lane id="town_w.49_0" index="0" allow="passenger" speed="13.89" length="49.13" width="3.50" shape="400.86,151.75,25.00 351.73,151.75,25.00"/>
    </edge>
    <edge id="town_w.98" from="town_w.98" to="town_w.147" priority="3" shape="351.73,150.00,25.00 310.00,150.00,25.00 308.05,150.19,25.00 306.17,150.76,25.00 303.26,152.66,25.00">
        <lane id="town_w.98_0" index="0" allow="passenger" speed="13.89" length="44.95" width="3.50" shape="351.73,151.75,25.00 310.09,151.75,25.00 308.39,151.91,25.00 306.86,152.40,25.00"/>
    </edge>

    <junction id="N" type="priority" x="450.00" y="500.00" z="25.00" incLanes="loop_e.1223_0 loop_e.1223_1 ramp_n.100_0 -loop_w.1223_0 -loop_w.1223_1" intLanes=":N_0_0 :N_0_1 :N_8_0 :N_3_0 :N_4_0 :N_5_0 :N_6_0 :N_6_1" shape="461.50,507.00,25.00 461.50,493.00,25.00 458.34,492.60,25.00 457.06,492.11,25.00 455.97,491.42,25.00 455.08,490.53,25.00 454.39,489.44,25.00 453.90,488.16,25.00 453.60,486.68,25.00 453.50,485.00,25.00 446.50,485.00,25.00 446.10,488.16,25.00 445.61,489.44,25.00 444.92,490.53,25.00 444.03,491.42,25.00 442.94,492.11,25.00 441.66,492.60,25.00 440.18,492.90,25.00 438.50,493.00,25.00 438.50,507.00,25.00" radius="8.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="S" type="priority" x="450.00" y="0.00" z="25.00" incLanes="-ramp_s.100_0 -loop_e.1223_0 -loop_e.1223_1 loop_w.1223_0 loop_w.1223_1" intLanes=":S_0_0 :S_1_0 :S_2_0 :S_3_0 :S_3_1 :S_5_0 :S_5_1 :S_8_0" shape="446.50,15.00,25.00 453.50,15.00,25.00 453.90,11.84,25.00 454.39,10.56,25.00 455.08,9.47,25.00 455.97,8.58,25.00 457.06,7.89,25.00 458.34,7.40,25.00 459.82,7.10,25.00 461.50,7.00,25.00 461.50,-7.00,25.00 438.50,-7.00,25.00 438.50,7.00,25.00 441.66,7.40,25.00 442.94,7.89,25.00 444.03,8.58,25.00 444.92,9.47,25.00 445.61,10.56,25.00 446.10,11.84,25.00 446.40,13.32,25.00" radius="8.00">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="10000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011100" foes="00011110" cont="1"/>
    </junction>
    <junction id="T1" type="priority" x="450.00" y="150.00" z="25.00" incLanes="-town_e.442_0 ramp_s.100_0 -town_w.442_0" intLanes=":T1_0_0 :T1_6_0 :T1_2_0 :T1_3_0 :T1_4_0 :T1_5_0" shape="461.50,153.50,25.00 461.50,146.50,25.00 458.34,146.10,25.00 457.06,145.61,25.00 455.97,144.92,25.00 455.08,144.03,25.00 454.39,142.94,25.00 453.90,141.66,25.00 453.60,140.18,25.00 453.50,138.50,25.00 446.50,138.50,25.00 446.10,141.66,25.00 445.61,142.94,25.00 444.92,144.03,25.00 444.03,144.92,25.00 442.94,145.61,25.00 441.66,146.10,25.00 440.18,146.40,25.00 438.50,146.50,25.00 438.50,153.50,25.00" radius="8.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="T2" type="priority" x="450.00" y="350.00" z="25.00" incLanes="-ramp_n.100_0 town_e.442_0 town_w.442_0" intLanes=":T2_0_0 :T2_1_0 :T2_2_0 :T2_3_0 :T2_4_0 :T2_6_0" shape="446.50,361.50,25.00 453.50,361.50,25.00 453.90,358.34,25.00 454.39,357.06,25.00 455.08,355.97,25.00 455.97,355.08,25.00 457.06,354.39,25.00 458.34,353.90,25.00 459.82,353.60,25.00 461.50,353.50,25.00 461.50,346.50,25.00 438.50,346.50,25.00 438.50,353.50,25.00 441.66,353.90,25.00 442.94,354.39,25.00 444.03,355.08,25.00 444.92,355.97,25.00 445.61,357.06,25.00 446.10,358.34,25.00 446.40,359.82,25.00" radius="8.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="loop_e.1028" type="priority" x="694.36" y="500.00" z="13.71" incLanes="loop_e.979_0 loop_e.979_1 -loop_e.196_0 -loop_e.196_1" intLanes=":loop_e.1028_0_0 :loop_e.1028_0_1 :loop_e.1028_2_0 :loop_e.1028_2_1" shape="694.36,507.00,13.71 694.36,493.00,13.71 694.36,507.00,13.71" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.1077" type="priority" x="645.54" y="500.00" z="16.95" incLanes="loop_e.1028_0 loop_e.1028_1 -loop_e.147_0 -loop_e.147_1" intLanes=":loop_e.1077_0_0 :loop_e.1077_0_1 :loop_e.1077_2_0 :loop_e.1077_2_1" shape="645.54,507.00,16.95 645.54,493.00,16.95 645.54,507.00,16.95" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.1125" type="priority" x="596.70" y="500.00" z="20.01" incLanes="loop_e.1077_0 loop_e.1077_1 -loop_e.98_0 -loop_e.98_1" intLanes=":loop_e.1125_0_0 :loop_e.1125_0_1 :loop_e.1125_2_0 :loop_e.1125_2_1" shape="596.70,507.00,20.01 596.70,493.00,20.01 596.70,507.00,20.01" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.1174" type="priority" x="547.83" y="500.00" z="22.57" incLanes="loop_e.1125_0 loop_e.1125_1 -loop_e.49_0 -loop_e.49_1" intLanes=":loop_e.1174_0_0 :loop_e.1174_0_1 :loop_e.1174_2_0 :loop_e.1174_2_1" shape="547.83,507.00,22.57 547.83,493.00,22.57 547.83,507.00,22.57" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.1223" type="priority" x="498.93" y="500.00" z="24.34" incLanes="loop_e.1174_0 loop_e.1174_1 -loop_e_0 -loop_e_1" intLanes=":loop_e.1223_0_0 :loop_e.1223_0_1 :loop_e.1223_2_0 :loop_e.1223_2_1" shape="498.93,507.00,24.34 498.93,493.00,24.34 498.93,507.00,24.34" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.147" type="priority" x="596.70" y="0.00" z="20.01" incLanes="-loop_e.1077_0 -loop_e.1077_1 loop_e.98_0 loop_e.98_1" intLanes=":loop_e.147_0_0 :loop_e.147_0_1 :loop_e.147_2_0 :loop_e.147_2_1" shape="596.70,7.00,20.01 596.70,-7.00,20.01 596.70,7.00,20.01" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.196" type="priority" x="645.54" y="0.00" z="16.95" incLanes="-loop_e.1028_0 -loop_e.1028_1 loop_e.147_0 loop_e.147_1" intLanes=":loop_e.196_0_0 :loop_e.196_0_1 :loop_e.196_2_0 :loop_e.196_2_1" shape="645.54,7.00,16.95 645.54,-7.00,16.95 645.54,7.00,16.95" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.245" type="priority" x="694.36" y="0.00" z="13.71" incLanes="-loop_e.979_0 -loop_e.979_1 loop_e.196_0 loop_e.196_1" intLanes=":loop_e.245_0_0 :loop_e.245_0_1 :loop_e.245_2_0 :loop_e.245_2_1" shape="694.36,7.00,13.71 694.36,-7.00,13.71 694.36,7.00,13.71" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.294" type="priority" x="743.20" y="0.00" z="10.59" incLanes="-loop_e.930_0 -loop_e.930_1 loop_e.245_0 loop_e.245_1" intLanes=":loop_e.294_0_0 :loop_e.294_0_1 :loop_e.294_2_0 :loop_e.294_2_1" shape="743.20,7.00,10.59 743.20,-7.00,10.59 743.20,7.00,10.59" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.343" type="priority" x="791.51" y="5.86" z="7.93" incLanes="-loop_e.881_0 -loop_e.881_1 loop_e.294_0 loop_e.294_1" intLanes=":loop_e.343_0_0 :loop_e.343_0_1 :loop_e.343_2_0 :loop_e.343_2_1" shape="789.66,12.61,7.93 793.64,-0.81,7.93 793.27,-0.92,7.93 789.46,12.56,7.93" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.391" type="priority" x="835.48" y="26.74" z="6.12" incLanes="-loop_e.832_0 -loop_e.832_1 loop_e.343_0 loop_e.343_1" intLanes=":loop_e.391_0_0 :loop_e.391_0_1 :loop_e.391_2_0 :loop_e.391_2_1" shape="831.55,32.54,6.12 839.64,21.11,6.12 839.30,20.87,6.12 831.43,32.45,6.12" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.440" type="priority" x="870.47" y="60.63" z="5.25" incLanes="-loop_e.783_0 -loop_e.783_1 loop_e.391_0 loop_e.391_1" intLanes=":loop_e.440_0_0 :loop_e.440_0_1 :loop_e.440_2_0 :loop_e.440_2_1" shape="864.91,64.88,5.25 876.20,56.61,5.25 875.97,56.29,5.25 864.80,64.74,5.25" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.489" type="priority" x="892.75" y="103.95" z="5.01" incLanes="-loop_e.734_0 -loop_e.734_1 loop_e.440_0 loop_e.440_1" intLanes=":loop_e.489_0_0 :loop_e.489_0_1 :loop_e.489_2_0 :loop_e.489_2_1" shape="886.11,106.18,5.01 899.47,102.00,5.01 899.35,101.61,5.01 886.06,106.02,5.01" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.49" type="priority" x="498.93" y="0.00" z="24.34" incLanes="-loop_e.1174_0 -loop_e.1174_1 loop_e_0 loop_e_1" intLanes=":loop_e.49_0_0 :loop_e.49_0_1 :loop_e.49_2_0 :loop_e.49_2_1" shape="498.93,7.00,24.34 498.93,-7.00,24.34 498.93,7.00,24.34" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.538" type="priority" x="900.00" y="152.13" z="5.00" incLanes="-loop_e.685_0 -loop_e.685_1 loop_e.489_0 loop_e.489_1" intLanes=":loop_e.538_0_0 :loop_e.538_0_1 :loop_e.538_2_0 :loop_e.538_2_1" shape="893.00,152.28,5.00 907.00,152.28,5.00 907.00,151.96,5.00 893.00,152.00,5.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.587" type="priority" x="900.00" y="201.07" z="5.00" incLanes="-loop_e.636_0 -loop_e.636_1 loop_e.538_0 loop_e.538_1" intLanes=":loop_e.587_0_0 :loop_e.587_0_1 :loop_e.587_2_0 :loop_e.587_2_1" shape="893.00,201.07,5.00 907.00,201.07,5.00 893.00,201.07,5.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.636" type="priority" x="900.00" y="250.00" z="5.00" incLanes="-loop_e.587_0 -loop_e.587_1 loop_e.587_0 loop_e.587_1" intLanes=":loop_e.636_0_0 :loop_e.636_0_1 :loop_e.636_2_0 :loop_e.636_2_1" shape="893.00,250.00,5.00 907.00,250.00,5.00 893.00,250.00,5.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.685" type="priority" x="900.00" y="298.93" z="5.00" incLanes="-loop_e.538_0 -loop_e.538_1 loop_e.636_0 loop_e.636_1" intLanes=":loop_e.685_0_0 :loop_e.685_0_1 :loop_e.685_2_0 :loop_e.685_2_1" shape="893.00,298.93,5.00 907.00,298.93,5.00 893.00,298.93,5.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.734" type="priority" x="900.00" y="347.87" z="5.00" incLanes="loop_e.685_0 loop_e.685_1 -loop_e.489_0 -loop_e.489_1" intLanes=":loop_e.734_0_0 :loop_e.734_0_1 :loop_e.734_2_0 :loop_e.734_2_1" shape="907.00,347.72,5.00 893.00,347.72,5.00 893.00,348.00,5.00 907.00,348.04,5.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.783" type="priority" x="892.75" y="396.05" z="5.01" incLanes="loop_e.734_0 loop_e.734_1 -loop_e.440_0 -loop_e.440_1" intLanes=":loop_e.783_0_0 :loop_e.783_0_1 :loop_e.783_2_0 :loop_e.783_2_1" shape="899.47,398.00,5.01 886.11,393.82,5.01 886.06,393.98,5.01 899.35,398.39,5.01" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.832" type="priority" x="870.47" y="439.37" z="5.25" incLanes="loop_e.783_0 loop_e.783_1 -loop_e.391_0 -loop_e.391_1" intLanes=":loop_e.832_0_0 :loop_e.832_0_1 :loop_e.832_2_0 :loop_e.832_2_1" shape="876.20,443.39,5.25 864.91,435.12,5.25 864.80,435.26,5.25 875.97,443.71,5.25" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.881" type="priority" x="835.48" y="473.26" z="6.12" incLanes="loop_e.832_0 loop_e.832_1 -loop_e.343_0 -loop_e.343_1" intLanes=":loop_e.881_0_0 :loop_e.881_0_1 :loop_e.881_2_0 :loop_e.881_2_1" shape="839.64,478.89,6.12 831.55,467.46,6.12 831.43,467.55,6.12 839.30,479.13,6.12" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.930" type="priority" x="791.51" y="494.14" z="7.93" incLanes="loop_e.881_0 loop_e.881_1 -loop_e.294_0 -loop_e.294_1" intLanes=":loop_e.930_0_0 :loop_e.930_0_1 :loop_e.930_2_0 :loop_e.930_2_1" shape="793.64,500.81,7.93 789.66,487.39,7.93 789.46,487.44,7.93 793.27,500.92,7.93" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.979" type="priority" x="743.20" y="500.00" z="10.59" incLanes="loop_e.930_0 loop_e.930_1 -loop_e.245_0 -loop_e.245_1" intLanes=":loop_e.979_0_0 :loop_e.979_0_1 :loop_e.979_2_0 :loop_e.979_2_1" shape="743.20,507.00,10.59 743.20,493.00,10.59 743.20,507.00,10.59" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_e.98" type="priority" x="547.83" y="0.00" z="22.57" incLanes="-loop_e.1125_0 -loop_e.1125_1 loop_e.49_0 loop_e.49_1" intLanes=":loop_e.98_0_0 :loop_e.98_0_1 :loop_e.98_2_0 :loop_e.98_2_1" shape="547.83,7.00,22.57 547.83,-7.00,22.57 547.83,7.00,22.57" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.1028" type="priority" x="205.64" y="0.00" z="36.29" incLanes="-loop_w.196_0 -loop_w.196_1 loop_w.979_0 loop_w.979_1" intLanes=":loop_w.1028_0_0 :loop_w.1028_0_1 :loop_w.1028_2_0 :loop_w.1028_2_1" shape="205.64,7.00,36.29 205.64,-7.00,36.29 205.64,7.00,36.29" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.1077" type="priority" x="254.46" y="0.00" z="33.05" incLanes="-loop_w.147_0 -loop_w.147_1 loop_w.1028_0 loop_w.1028_1" intLanes=":loop_w.1077_0_0 :loop_w.1077_0_1 :loop_w.1077_2_0 :loop_w.1077_2_1" shape="254.46,7.00,33.05 254.46,-7.00,33.05 254.46,7.00,33.05" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.1125" type="priority" x="303.30" y="0.00" z="29.99" incLanes="-loop_w.98_0 -loop_w.98_1 loop_w.1077_0 loop_w.1077_1" intLanes=":loop_w.1125_0_0 :loop_w.1125_0_1 :loop_w.1125_2_0 :loop_w.1125_2_1" shape="303.30,7.00,29.99 303.30,-7.00,29.99 303.30,7.00,29.99" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.1174" type="priority" x="352.17" y="0.00" z="27.43" incLanes="-loop_w.49_0 -loop_w.49_1 loop_w.1125_0 loop_w.1125_1" intLanes=":loop_w.1174_0_0 :loop_w.1174_0_1 :loop_w.1174_2_0 :loop_w.1174_2_1" shape="352.17,7.00,27.43 352.17,-7.00,27.43 352.17,7.00,27.43" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.1223" type="priority" x="401.07" y="0.00" z="25.66" incLanes="-loop_w_0 -loop_w_1 loop_w.1174_0 loop_w.1174_1" intLanes=":loop_w.1223_0_0 :loop_w.1223_0_1 :loop_w.1223_2_0 :loop_w.1223_2_1" shape="401.07,7.00,25.66 401.07,-7.00,25.66 401.07,7.00,25.66" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.147" type="priority" x="303.30" y="500.00" z="29.99" incLanes="loop_w.98_0 loop_w.98_1 -loop_w.1077_0 -loop_w.1077_1" intLanes=":loop_w.147_0_0 :loop_w.147_0_1 :loop_w.147_2_0 :loop_w.147_2_1" shape="303.30,507.00,29.99 303.30,493.00,29.99 303.30,507.00,29.99" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.196" type="priority" x="254.46" y="500.00" z="33.05" incLanes="loop_w.147_0 loop_w.147_1 -loop_w.1028_0 -loop_w.1028_1" intLanes=":loop_w.196_0_0 :loop_w.196_0_1 :loop_w.196_2_0 :loop_w.196_2_1" shape="254.46,507.00,33.05 254.46,493.00,33.05 254.46,507.00,33.05" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.245" type="priority" x="205.64" y="500.00" z="36.29" incLanes="loop_w.196_0 loop_w.196_1 -loop_w.979_0 -loop_w.979_1" intLanes=":loop_w.245_0_0 :loop_w.245_0_1 :loop_w.245_2_0 :loop_w.245_2_1" shape="205.64,507.00,36.29 205.64,493.00,36.29 205.64,507.00,36.29" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.294" type="priority" x="156.80" y="500.00" z="39.41" incLanes="loop_w.245_0 loop_w.245_1 -loop_w.930_0 -loop_w.930_1" intLanes=":loop_w.294_0_0 :loop_w.294_0_1 :loop_w.294_2_0 :loop_w.294_2_1" shape="156.80,507.00,39.41 156.80,493.00,39.41 156.80,507.00,39.41" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.343" type="priority" x="108.49" y="494.14" z="42.07" incLanes="loop_w.294_0 loop_w.294_1 -loop_w.881_0 -loop_w.881_1" intLanes=":loop_w.343_0_0 :loop_w.343_0_1 :loop_w.343_2_0 :loop_w.343_2_1" shape="106.73,500.92,42.07 110.54,487.44,42.07 110.34,487.39,42.07 106.36,500.81,42.07" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.391" type="priority" x="64.52" y="473.26" z="43.88" incLanes="loop_w.343_0 loop_w.343_1 -loop_w.832_0 -loop_w.832_1" intLanes=":loop_w.391_0_0 :loop_w.391_0_1 :loop_w.391_2_0 :loop_w.391_2_1" shape="60.70,479.13,43.88 68.57,467.55,43.88 68.45,467.46,43.88 60.36,478.89,43.88" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.440" type="priority" x="29.53" y="439.37" z="44.75" incLanes="loop_w.391_0 loop_w.391_1 -loop_w.783_0 -loop_w.783_1" intLanes=":loop_w.440_0_0 :loop_w.440_0_1 :loop_w.440_2_0 :loop_w.440_2_1" shape="24.03,443.71,44.75 35.20,435.26,44.75 35.09,435.12,44.75 23.80,443.39,44.75" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.489" type="priority" x="7.25" y="396.05" z="44.98" incLanes="loop_w.440_0 loop_w.440_1 -loop_w.734_0 -loop_w.734_1" intLanes=":loop_w.489_0_0 :loop_w.489_0_1 :loop_w.489_2_0 :loop_w.489_2_1" shape="0.65,398.39,44.98 13.94,393.98,44.98 13.89,393.82,44.98 0.53,398.00,44.98" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.49" type="priority" x="401.07" y="500.00" z="25.66" incLanes="loop_w_0 loop_w_1 -loop_w.1174_0 -loop_w.1174_1" intLanes=":loop_w.49_0_0 :loop_w.49_0_1 :loop_w.49_2_0 :loop_w.49_2_1" shape="401.07,507.00,25.66 401.07,493.00,25.66 401.07,507.00,25.66" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.538" type="priority" x="0.00" y="347.87" z="45.00" incLanes="loop_w.489_0 loop_w.489_1 -loop_w.685_0 -loop_w.685_1" intLanes=":loop_w.538_0_0 :loop_w.538_0_1 :loop_w.538_2_0 :loop_w.538_2_1" shape="-7.00,348.04,45.00 7.00,348.00,45.00 7.00,347.72,45.00 -7.00,347.72,45.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.587" type="priority" x="0.00" y="298.93" z="45.00" incLanes="loop_w.538_0 loop_w.538_1 -loop_w.636_0 -loop_w.636_1" intLanes=":loop_w.587_0_0 :loop_w.587_0_1 :loop_w.587_2_0 :loop_w.587_2_1" shape="-7.00,298.93,45.00 7.00,298.93,45.00 -7.00,298.93,45.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.636" type="priority" x="0.00" y="250.00" z="45.00" incLanes="loop_w.587_0 loop_w.587_1 -loop_w.587_0 -loop_w.587_1" intLanes=":loop_w.636_0_0 :loop_w.636_0_1 :loop_w.636_2_0 :loop_w.636_2_1" shape="-7.00,250.00,45.00 7.00,250.00,45.00 -7.00,250.00,45.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.685" type="priority" x="0.00" y="201.07" z="45.00" incLanes="loop_w.636_0 loop_w.636_1 -loop_w.538_0 -loop_w.538_1" intLanes=":loop_w.685_0_0 :loop_w.685_0_1 :loop_w.685_2_0 :loop_w.685_2_1" shape="-7.00,201.07,45.00 7.00,201.07,45.00 -7.00,201.07,45.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.734" type="priority" x="0.00" y="152.13" z="45.00" incLanes="loop_w.685_0 loop_w.685_1 -loop_w.489_0 -loop_w.489_1" intLanes=":loop_w.734_0_0 :loop_w.734_0_1 :loop_w.734_2_0 :loop_w.734_2_1" shape="-7.00,152.28,45.00 7.00,152.28,45.00 7.00,152.00,45.00 -7.00,151.96,45.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.783" type="priority" x="7.25" y="103.95" z="44.98" incLanes="-loop_w.440_0 -loop_w.440_1 loop_w.734_0 loop_w.734_1" intLanes=":loop_w.783_0_0 :loop_w.783_0_1 :loop_w.783_2_0 :loop_w.783_2_1" shape="13.94,106.02,44.98 0.65,101.61,44.98 0.53,102.00,44.98 13.89,106.18,44.98" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.832" type="priority" x="29.53" y="60.63" z="44.75" incLanes="-loop_w.391_0 -loop_w.391_1 loop_w.783_0 loop_w.783_1" intLanes=":loop_w.832_0_0 :loop_w.832_0_1 :loop_w.832_2_0 :loop_w.832_2_1" shape="35.20,64.74,44.75 24.03,56.29,44.75 23.80,56.61,44.75 35.09,64.88,44.75" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.881" type="priority" x="64.52" y="26.74" z="43.88" incLanes="-loop_w.343_0 -loop_w.343_1 loop_w.832_0 loop_w.832_1" intLanes=":loop_w.881_0_0 :loop_w.881_0_1 :loop_w.881_2_0 :loop_w.881_2_1" shape="68.57,32.45,43.88 60.70,20.87,43.88 60.36,21.11,43.88 68.45,32.54,43.88" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.930" type="priority" x="108.49" y="5.86" z="42.07" incLanes="-loop_w.294_0 -loop_w.294_1 loop_w.881_0 loop_w.881_1" intLanes=":loop_w.930_0_0 :loop_w.930_0_1 :loop_w.930_2_0 :loop_w.930_2_1" shape="110.54,12.56,42.07 106.73,-0.92,42.07 106.36,-0.81,42.07 110.34,12.61,42.07" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.979" type="priority" x="156.80" y="0.00" z="39.41" incLanes="-loop_w.245_0 -loop_w.245_1 loop_w.930_0 loop_w.930_1" intLanes=":loop_w.979_0_0 :loop_w.979_0_1 :loop_w.979_2_0 :loop_w.979_2_1" shape="156.80,7.00,39.41 156.80,-7.00,39.41 156.80,7.00,39.41" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="loop_w.98" type="priority" x="352.17" y="500.00" z="27.43" incLanes="loop_w.49_0 loop_w.49_1 -loop_w.1125_0 -loop_w.1125_1" intLanes=":loop_w.98_0_0 :loop_w.98_0_1 :loop_w.98_2_0 :loop_w.98_2_1" shape="352.17,507.00,27.43 352.17,493.00,27.43 352.17,507.00,27.43" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ramp_n.100" type="priority" x="450.00" y="450.00" z="25.00" incLanes="-ramp_n_0 ramp_n.50_0" intLanes=":ramp_n.100_0_0 :ramp_n.100_1_0" shape="446.50,450.00,25.00 453.50,450.00,25.00 446.50,450.00,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ramp_n.50" type="priority" x="450.00" y="400.00" z="25.00" incLanes="-ramp_n.50_0 ramp_n_0" intLanes=":ramp_n.50_0_0 :ramp_n.50_1_0" shape="446.50,400.00,25.00 453.50,400.00,25.00 446.50,400.00,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ramp_s.100" type="priority" x="450.00" y="100.00" z="25.00" incLanes="-ramp_s_0 ramp_s.50_0" intLanes=":ramp_s.100_0_0 :ramp_s.100_1_0" shape="446.50,100.00,25.00 453.50,100.00,25.00 446.50,100.00,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ramp_s.50" type="priority" x="450.00" y="50.00" z="25.00" incLanes="-ramp_s.50_0 ramp_s_0" intLanes=":ramp_s.50_0_0 :ramp_s.50_1_0" shape="446.50,50.00,25.00 453.50,50.00,25.00 446.50,50.00,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.147" type="priority" x="596.74" y="152.66" z="25.00" incLanes="-town_e.295_0 town_e.98_0" intLanes=":town_e.147_0_0 :town_e.147_1_0" shape="594.63,155.45,25.00 599.07,150.04,25.00 598.46,149.53,25.00 598.23,149.33,25.00 598.03,149.16,25.00 597.83,149.01,25.00 597.62,148.86,25.00 597.37,148.70,25.00 597.06,148.52,25.00 596.67,148.31,25.00 592.09,153.89,25.00 592.87,154.13,25.00 593.16,154.23,25.00 593.41,154.34,25.00 593.63,154.46,25.00 593.85,154.63,25.00 594.07,154.83,25.00 594.32,155.10,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.197" type="priority" x="600.00" y="200.86" z="25.00" incLanes="-town_e.246_0 town_e.147_0" intLanes=":town_e.197_0_0 :town_e.197_1_0" shape="596.50,200.86,25.00 603.50,200.86,25.00 596.50,200.86,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.246" type="priority" x="600.00" y="250.00" z="25.00" incLanes="-town_e.197_0 town_e.197_0" intLanes=":town_e.246_0_0 :town_e.246_1_0" shape="596.50,250.00,25.00 603.50,250.00,25.00 596.50,250.00,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.295" type="priority" x="600.00" y="299.14" z="25.00" incLanes="-town_e.147_0 town_e.246_0" intLanes=":town_e.295_0_0 :town_e.295_1_0" shape="596.50,299.14,25.00 603.50,299.14,25.00 596.50,299.14,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.344" type="priority" x="596.74" y="347.34" z="25.00" incLanes="town_e.295_0 -town_e.98_0" intLanes=":town_e.344_0_0 :town_e.344_1_0" shape="599.89,349.15,25.00 594.52,344.63,25.00 593.98,345.23,25.00 593.75,345.44,25.00 593.52,345.59,25.00 593.29,345.72,25.00 593.04,345.82,25.00 592.74,345.92,25.00 591.95,346.15,25.00 596.54,351.76,25.00 597.57,351.22,25.00 597.95,351.00,25.00 598.27,350.80,25.00 598.56,350.58,25.00 598.84,350.33,25.00 599.14,350.02,25.00 599.48,349.63,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.393" type="priority" x="548.27" y="350.00" z="25.00" incLanes="town_e.344_0 -town_e.49_0" intLanes=":town_e.393_0_0 :town_e.393_1_0" shape="548.27,353.50,25.00 548.27,346.50,25.00 548.27,353.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.442" type="priority" x="499.14" y="350.00" z="25.00" incLanes="town_e.393_0 -town_e_0" intLanes=":town_e.442_0_0 :town_e.442_1_0" shape="499.14,353.50,25.00 499.14,346.50,25.00 499.14,353.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.49" type="priority" x="499.14" y="150.00" z="25.00" incLanes="-town_e.393_0 town_e_0" intLanes=":town_e.49_0_0 :town_e.49_1_0" shape="499.14,153.50,25.00 499.14,146.50,25.00 499.14,153.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_e.98" type="priority" x="548.27" y="150.00" z="25.00" incLanes="-town_e.344_0 town_e.49_0" intLanes=":town_e.98_0_0 :town_e.98_1_0" shape="548.27,153.50,25.00 548.27,146.50,25.00 548.27,153.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.147" type="priority" x="303.26" y="152.66" z="25.00" incLanes="town_w.98_0 -town_w.295_0" intLanes=":town_w.147_0_0 :town_w.147_1_0" shape="308.05,153.85,25.00 303.46,148.24,25.00 302.44,148.78,25.00 302.07,148.99,25.00 301.75,149.19,25.00 301.46,149.41,25.00 301.17,149.66,25.00 300.88,149.96,25.00 300.53,150.34,25.00 300.13,150.83,25.00 305.48,155.37,25.00 306.03,154.77,25.00 306.26,154.56,25.00 306.48,154.41,25.00 306.71,154.28,25.00 306.96,154.18,25.00 307.26,154.08,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.197" type="priority" x="300.00" y="200.86" z="25.00" incLanes="-town_w.246_0 town_w.147_0" intLanes=":town_w.197_0_0 :town_w.197_1_0" shape="296.50,200.86,25.00 303.50,200.86,25.00 296.50,200.86,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.246" type="priority" x="300.00" y="250.00" z="25.00" incLanes="-town_w.197_0 town_w.197_0" intLanes=":town_w.246_0_0 :town_w.246_1_0" shape="296.50,250.00,25.00 303.50,250.00,25.00 296.50,250.00,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.295" type="priority" x="300.00" y="299.14" z="25.00" incLanes="-town_w.147_0 town_w.246_0" intLanes=":town_w.295_0_0 :town_w.295_1_0" shape="296.50,299.14,25.00 303.50,299.14,25.00 296.50,299.14,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.344" type="priority" x="303.26" y="347.34" z="25.00" incLanes="-town_w.98_0 town_w.295_0" intLanes=":town_w.344_0_0 :town_w.344_1_0" shape="303.34,351.70,25.00 307.92,346.11,25.00 307.14,345.88,25.00 306.85,345.77,25.00 306.60,345.67,25.00 306.37,345.54,25.00 306.16,345.38,25.00 305.93,345.17,25.00 305.68,344.90,25.00 305.38,344.55,25.00 300.94,349.96,25.00 301.55,350.48,25.00 301.78,350.67,25.00 301.98,350.84,25.00 302.18,351.00,25.00 302.39,351.15,25.00 302.64,351.31,25.00 302.95,351.49,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.393" type="priority" x="351.73" y="350.00" z="25.00" incLanes="-town_w.49_0 town_w.344_0" intLanes=":town_w.393_0_0 :town_w.393_1_0" shape="351.73,353.50,25.00 351.73,346.50,25.00 351.73,353.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.442" type="priority" x="400.86" y="350.00" z="25.00" incLanes="-town_w_0 town_w.393_0" intLanes=":town_w.442_0_0 :town_w.442_1_0" shape="400.86,353.50,25.00 400.86,346.50,25.00 400.86,353.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.49" type="priority" x="400.86" y="150.00" z="25.00" incLanes="town_w_0 -town_w.393_0" intLanes=":town_w.49_0_0 :town_w.49_1_0" shape="400.86,153.50,25.00 400.86,146.50,25.00 400.86,153.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="town_w.98" type="priority" x="351.73" y="150.00" z="25.00" incLanes="town_w.49_0 -town_w.344_0" intLanes=":town_w.98_0_0 :town_w.98_1_0" shape="351.73,153.50,25.00 351.73,146.50,25.00 351.73,153.50,25.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":N_8_0" type="internal" x="456.71" y="500.89" z="24.96" incLanes=":N_2_0 -loop_w.1223_0 -loop_w.1223_1" intLanes=":N_4_0 :N_5_0 :N_6_0 :N_6_1"/>
    <junction id=":S_8_0" type="internal" x="443.29" y="-0.89" z="25.04" incLanes=":S_7_0 -loop_e.1223_0 -loop_e.1223_1" intLanes=":S_1_0 :S_2_0 :S_3_0 :S_3_1"/>
    <junction id=":T1_6_0" type="internal" x="455.70" y="150.92" z="25.00" incLanes=":T1_1_0 -town_w.442_0" intLanes=":T1_3_0 :T1_4_0 :T1_5_0"/>
    <junction id=":T2_6_0" type="internal" x="444.30" y="349.08" z="25.00" incLanes=":T2_5_0 town_e.442_0" intLanes=":T2_1_0 :T2_2_0 :T2_3_0"/>

    <connection from="-loop_e" to="-loop_e.49" fromLane="0" toLane="0" via=":loop_e.1223_2_0" dir="s" state="M"/>
    <connection from="-loop_e" to="-loop_e.49" fromLane="1" toLane="1" via=":loop_e.1223_2_1" dir="s" state="M"/>
    <connection from="-loop_e.1028" to="-loop_e.1077" fromLane="0" toLane="0" via=":loop_e.196_0_0" dir="s" state="M"/>
    <connection from="-loop_e.1028" to="-loop_e.1077" fromLane="1" toLane="1" via=":loop_e.196_0_1" dir="s" state="M"/>
    <connection from="-loop_e.1077" to="-loop_e.1125" fromLane="0" toLane="0" via=":loop_e.147_0_0" dir="s" state="M"/>
    <connection from="-loop_e.1077" to="-loop_e.1125" fromLane="1" toLane="1" via=":loop_e.147_0_1" dir="s" state="M"/>
    <connection from="-loop_e.1125" to="-loop_e.1174" fromLane="0" toLane="0" via=":loop_e.98_0_0" dir="s" state="M"/>
    <connection from="-loop_e.1125" to="-loop_e.1174" fromLane="1" toLane="1" via=":loop_e.98_0_1" dir="s" state="M"/>
    <connection from="-loop_e.1174" to="-loop_e.1223" fromLane="0" toLane="0" via=":loop_e.49_0_0" dir="s" state="M"/>
    <connection from="-loop_e.1174" to="-loop_e.1223" fromLane="1" toLane="1" via=":loop_e.49_0_1" dir="s" state="M"/>
    <connection from="-loop_e.1223" to="ramp_s" fromLane="0" toLane="0" via=":S_2_0" dir="r" state="M"/>
    <connection from="-loop_e.1223" to="-loop_w" fromLane="0" toLane="0" via=":S_3_0" dir="s" state="M"/>
    <connection from="-loop_e.1223" to="-loop_w" fromLane="1" toLane="1" via=":S_3_1" dir="s" state="M"/>
    <connection from="-loop_e.147" to="-loop_e.196" fromLane="0" toLane="0" via=":loop_e.1077_2_0" dir="s" state="M"/>
    <connection from="-loop_e.147" to="-loop_e.196" fromLane="1" toLane="1" via=":loop_e.1077_2_1" dir="s" state="M"/>
    <connection from="-loop_e.196" to="-loop_e.245" fromLane="0" toLane="0" via=":loop_e.1028_2_0" dir="s" state="M"/>
    <connection from="-loop_e.196" to="-loop_e.245" fromLane="1" toLane="1" via=":loop_e.1028_2_1" dir="s" state="M"/>
    <connection from="-loop_e.245" to="-loop_e.294" fromLane="0" toLane="0" via=":loop_e.979_2_0" dir="s" state="M"/>
    <connection from="-loop_e.245" to="-loop_e.294" fromLane="1" toLane="1" via=":loop_e.979_2_1" dir="s" state="M"/>
    <connection from="-loop_e.294" to="-loop_e.343" fromLane="0" toLane="0" via=":loop_e.930_2_0" dir="s" state="M"/>
    <connection from="-loop_e.294" to="-loop_e.343" fromLane="1" toLane="1" via=":loop_e.930_2_1" dir="s" state="M"/>
    <connection from="-loop_e.343" to="-loop_e.391" fromLane="0" toLane="0" via=":loop_e.881_2_0" dir="s" state="M"/>
    <connection from="-loop_e.343" to="-loop_e.391" fromLane="1" toLane="1" via=":loop_e.881_2_1" dir="s" state="M"/>
    <connection from="-loop_e.391" to="-loop_e.440" fromLane="0" toLane="0" via=":loop_e.832_2_0" dir="s" state="M"/>
    <connection from="-loop_e.391" to="-loop_e.440" fromLane="1" toLane="1" via=":loop_e.832_2_1" dir="s" state="M"/>
    <connection from="-loop_e.440" to="-loop_e.489" fromLane="0" toLane="0" via=":loop_e.783_2_0" dir="s" state="M"/>
    <connection from="-loop_e.440" to="-loop_e.489" fromLane="1" toLane="1" via=":loop_e.783_2_1" dir="s" state="M"/>
    <connection from="-loop_e.489" to="-loop_e.538" fromLane="0" toLane="0" via=":loop_e.734_2_0" dir="s" state="M"/>
    <connection from="-loop_e.489" to="-loop_e.538" fromLane="1" toLane="1" via=":loop_e.734_2_1" dir="s" state="M"/>
    <connection from="-loop_e.49" to="-loop_e.98" fromLane="0" toLane="0" via=":loop_e.1174_2_0" dir="s" state="M"/>
    <connection from="-loop_e.49" to="-loop_e.98" fromLane="1" toLane="1" via=":loop_e.1174_2_1" dir="s" state="M"/>
    <connection from="-loop_e.538" to="-loop_e.587" fromLane="0" toLane="0" via=":loop_e.685_0_0" dir="s" state="M"/>
    <connection from="-loop_e.538" to="-loop_e.587" fromLane="1" toLane="1" via=":loop_e.685_0_1" dir="s" state="M"/>
    <connection from="-loop_e.587" to="-loop_e.636" fromLane="0" toLane="0" via=":loop_e.636_0_0" dir="s" state="M"/>
    <connection from="-loop_e.587" to="-loop_e.636" fromLane="1" toLane="1" via=":loop_e.636_0_1" dir="s" state="M"/>
    <connection from="-loop_e.636" to="-loop_e.685" fromLane="0" toLane="0" via=":loop_e.587_0_0" dir="s" state="M"/>
    <connection from="-loop_e.636" to="-loop_e.685" fromLane="1" toLane="1" via=":loop_e.587_0_1" dir="s" state="M"/>
    <connection from="-loop_e.685" to="-loop_e.734" fromLane="0" toLane="0" via=":loop_e.538_0_0" dir="s" state="M"/>
    <connection from="-loop_e.685" to="-loop_e.734" fromLane="1" toLane="1" via=":loop_e.538_0_1" dir="s" state="M"/>
    <connection from="-loop_e.734" to="-loop_e.783" fromLane="0" toLane="0" via=":loop_e.489_0_0" dir="s" state="M"/>
    <connection from="-loop_e.734" to="-loop_e.783" fromLane="1" toLane="1" via=":loop_e.489_0_1" dir="s" state="M"/>
    <connection from="-loop_e.783" to="-loop_e.832" fromLane="0" toLane="0" via=":loop_e.440_0_0" dir="s" state="M"/>
    <connection from="-loop_e.783" to="-loop_e.832" fromLane="1" toLane="1" via=":loop_e.440_0_1" dir="s" state="M"/>
    <connection from="-loop_e.832" to="-loop_e.881" fromLane="0" toLane="0" via=":loop_e.391_0_0" dir="s" state="M"/>
    <connection from="-loop_e.832" to="-loop_e.881" fromLane="1" toLane="1" via=":loop_e.391_0_1" dir="s" state="M"/>
    <connection from="-loop_e.881" to="-loop_e.930" fromLane="0" toLane="0" via=":loop_e.343_0_0" dir="s" state="M"/>
    <connection from="-loop_e.881" to="-loop_e.930" fromLane="1" toLane="1" via=":loop_e.343_0_1" dir="s" state="M"/>
    <connection from="-loop_e.930" to="-loop_e.979" fromLane="0" toLane="0" via=":loop_e.294_0_0" dir="s" state="M"/>
    <connection from="-loop_e.930" to="-loop_e.979" fromLane="1" toLane="1" via=":loop_e.294_0_1" dir="s" state="M"/>
    <connection from="-loop_e.979" to="-loop_e.1028" fromLane="0" toLane="0" via=":loop_e.245_0_0" dir="s" state="M"/>
    <connection from="-loop_e.979" to="-loop_e.1028" fromLane="1" toLane="1" via=":loop_e.245_0_1" dir="s" state="M"/>
    <connection from="-loop_e.98" to="-loop_e.147" fromLane="0" toLane="0" via=":loop_e.1125_2_0" dir="s" state="M"/>
    <connection from="-loop_e.98" to="-loop_e.147" fromLane="1" toLane="1" via=":loop_e.1125_2_1" dir="s" state="M"/>
    <connection from="-loop_w" to="-loop_w.49" fromLane="0" toLane="0" via=":loop_w.1223_0_0" dir="s" state="M"/>
    <connection from="-loop_w" to="-loop_w.49" fromLane="1" toLane="1" via=":loop_w.1223_0_1" dir="s" state="M"/>
    <connection from="-loop_w.1028" to="-loop_w.1077" fromLane="0" toLane="0" via=":loop_w.196_2_0" dir="s" state="M"/>
    <connection from="-loop_w.1028" to="-loop_w.1077" fromLane="1" toLane="1" via=":loop_w.196_2_1" dir="s" state="M"/>
    <connection from="-loop_w.1077" to="-loop_w.1125" fromLane="0" toLane="0" via=":loop_w.147_2_0" dir="s" state="M"/>
    <connection from="-loop_w.1077" to="-loop_w.1125" fromLane="1" toLane="1" via=":loop_w.147_2_1" dir="s" state="M"/>
    <connection from="-loop_w.1125" to="-loop_w.1174" fromLane="0" toLane="0" via=":loop_w.98_2_0" dir="s" state="M"/>
    <connection from="-loop_w.1125" to="-loop_w.1174" fromLane="1" toLane="1" via=":loop_w.98_2_1" dir="s" state="M"/>
    <connection from="-loop_w.1174" to="-loop_w.1223" fromLane="0" toLane="0" via=":loop_w.49_2_0" dir="s" state="M"/>
    <connection from="-loop_w.1174" to="-loop_w.1223" fromLane="1" toLane="1" via=":loop_w.49_2_1" dir="s" state="M"/>
    <connection from="-loop_w.1223" to="-ramp_n" fromLane="0" toLane="0" via=":N_5_0" dir="r" state="M"/>
    <connection from="-loop_w.1223" to="-loop_e" fromLane="0" toLane="0" via=":N_6_0" dir="s" state="M"/>
    <connection from="-loop_w.1223" to="-loop_e" fromLane="1" toLane="1" via=":N_6_1" dir="s" state="M"/>
    <connection from="-loop_w.147" to="-loop_w.196" fromLane="0" toLane="0" via=":loop_w.1077_0_0" dir="s" state="M"/>
    <connection from="-loop_w.147" to="-loop_w.196" fromLane="1" toLane="1" via=":loop_w.1077_0_1" dir="s" state="M"/>
    <connection from="-loop_w.196" to="-loop_w.245" fromLane="0" toLane="0" via=":loop_w.1028_0_0" dir="s" state="M"/>
    <connection from="-loop_w.196" to="-loop_w.245" fromLane="1" toLane="1" via=":loop_w.1028_0_1" dir="s" state="M"/>
    <connection from="-loop_w.245" to="-loop_w.294" fromLane="0" toLane="0" via=":loop_w.979_0_0" dir="s" state="M"/>
    <connection from="-loop_w.245" to="-loop_w.294" fromLane="1" toLane="1" via=":loop_w.979_0_1" dir="s" state="M"/>
    <connection from="-loop_w.294" to="-loop_w.343" fromLane="0" toLane="0" via=":loop_w.930_0_0" dir="s" state="M"/>
    <connection from="-loop_w.294" to="-loop_w.343" fromLane="1" toLane="1" via=":loop_w.930_0_1" dir="s" state="M"/>
    <connection from="-loop_w.343" to="-loop_w.391" fromLane="0" toLane="0" via=":loop_w.881_0_0" dir="s" state="M"/>
    <connection from="-loop_w.343" to="-loop_w.391" fromLane="1" toLane="1" via=":loop_w.881_0_1" dir="s" state="M"/>
    <connection from="-loop_w.391" to="-loop_w.440" fromLane="0" toLane="0" via=":loop_w.832_0_0" dir="s" state="M"/>
    <connection from="-loop_w.391" to="-loop_w.440" fromLane="1" toLane="1" via=":loop_w.832_0_1" dir="s" state="M"/>
    <connection from="-loop_w.440" to="-loop_w.489" fromLane="0" toLane="0" via=":loop_w.783_0_0" dir="s" state="M"/>
    <connection from="-loop_w.440" to="-loop_w.489" fromLane="1" toLane="1" via=":loop_w.783_0_1" dir="s" state="M"/>
    <connection from="-loop_w.489" to="-loop_w.538" fromLane="0" toLane="0" via=":loop_w.734_2_0" dir="s" state="M"/>
    <connection from="-loop_w.489" to="-loop_w.538" fromLane="1" toLane="1" via=":loop_w.734_2_1" dir="s" state="M"/>
    <connection from="-loop_w.49" to="-loop_w.98" fromLane="0" toLane="0" via=":loop_w.1174_0_0" dir="s" state="M"/>
    <connection from="-loop_w.49" to="-loop_w.98" fromLane="1" toLane="1" via=":loop_w.1174_0_1" dir="s" state="M"/>
    <connection from="-loop_w.538" to="-loop_w.587" fromLane="0" toLane="0" via=":loop_w.685_2_0" dir="s" state="M"/>
    <connection from="-loop_w.538" to="-loop_w.587" fromLane="1" toLane="1" via=":loop_w.685_2_1" dir="s" state="M"/>
    <connection from="-loop_w.587" to="-loop_w.636" fromLane="0" toLane="0" via=":loop_w.636_2_0" dir="s" state="M"/>
    <connection from="-loop_w.587" to="-loop_w.636" fromLane="1" toLane="1" via=":loop_w.636_2_1" dir="s" state="M"/>
    <connection from="-loop_w.636" to="-loop_w.685" fromLane="0" toLane="0" via=":loop_w.587_2_0" dir="s" state="M"/>
    <connection from="-loop_w.636" to="-loop_w.685" fromLane="1" toLane="1" via=":loop_w.587_2_1" dir="s" state="M"/>
    <connection from="-loop_w.685" to="-loop_w.734" fromLane="0" toLane="0" via=":loop_w.538_2_0" dir="s" state="M"/>
    <connection from="-loop_w.685" to="-loop_w.734" fromLane="1" toLane="1" via=":loop_w.538_2_1" dir="s" state="M"/>
    <connection from="-loop_w.734" to="-loop_w.783" fromLane="0" toLane="0" via=":loop_w.489_2_0" dir="s" state="M"/>
    <connection from="-loop_w.734" to="-loop_w.783" fromLane="1" toLane="1" via=":loop_w.489_2_1" dir="s" state="M"/>
    <connection from="-loop_w.783" to="-loop_w.832" fromLane="0" toLane="0" via=":loop_w.440_2_0" dir="s" state="M"/>
    <connection from="-loop_w.783" to="-loop_w.832" fromLane="1" toLane="1" via=":loop_w.440_2_1" dir="s" state="M"/>
    <connection from="-loop_w.832" to="-loop_w.881" fromLane="0" toLane="0" via=":loop_w.391_2_0" dir="s" state="M"/>
    <connection from="-loop_w.832" to="-loop_w.881" fromLane="1" toLane="1" via=":loop_w.391_2_1" dir="s" state="M"/>
    <connection from="-loop_w.881" to="-loop_w.930" fromLane="0" toLane="0" via=":loop_w.343_2_0" dir="s" state="M"/>
    <connection from="-loop_w.881" to="-loop_w.930" fromLane="1" toLane="1" via=":loop_w.343_2_1" dir="s" state="M"/>
    <connection from="-loop_w.930" to="-loop_w.979" fromLane="0" toLane="0" via=":loop_w.294_2_0" dir="s" state="M"/>
    <connection from="-loop_w.930" to="-loop_w.979" fromLane="1" toLane="1" via=":loop_w.294_2_1" dir="s" state="M"/>
    <connection from="-loop_w.979" to="-loop_w.1028" fromLane="0" toLane="0" via=":loop_w.245_2_0" dir="s" state="M"/>
    <connection from="-loop_w.979" to="-loop_w.1028" fromLane="1" toLane="1" via=":loop_w.245_2_1" dir="s" state="M"/>
    <connection from="-loop_w.98" to="-loop_w.147" fromLane="0" toLane="0" via=":loop_w.1125_0_0" dir="s" state="M"/>
    <connection from="-loop_w.98" to="-loop_w.147" fromLane="1" toLane="1" via=":loop_w.1125_0_1" dir="s" state="M"/>
    <connection from="-ramp_n" to="-ramp_n.50" fromLane="0" toLane="0" via=":ramp_n.100_0_0" dir="s" state="M"/>
    <connection from="-ramp_n.100" to="-town_w" fromLane="0" toLane="0" via=":T2_0_0" dir="r" state="m"/>
    <connection from="-ramp_n.100" to="-town_e" fromLane="0" toLane="0" via=":T2_1_0" dir="l" state="m"/>
    <connection from="-ramp_n.50" to="-ramp_n.100" fromLane="0" toLane="0" via=":ramp_n.50_0_0" dir="s" state="M"/>
    <connection from="-ramp_s" to="-ramp_s.50" fromLane="0" toLane="0" via=":ramp_s.100_0_0" dir="s" state="M"/>
    <connection from="-ramp_s.100" to="-loop_w" fromLane="0" toLane="0" via=":S_0_0" dir="r" state="m"/>
    <connection from="-ramp_s.100" to="loop_e" fromLane="0" toLane="1" via=":S_1_0" dir="l" state="m"/>
    <connection from="-ramp_s.50" to="-ramp_s.100" fromLane="0" toLane="0" via=":ramp_s.50_0_0" dir="s" state="M"/>
    <connection from="-town_e" to="-town_e.49" fromLane="0" toLane="0" via=":town_e.442_1_0" dir="s" state="M"/>
    <connection from="-town_e.147" to="-town_e.197" fromLane="0" toLane="0" via=":town_e.295_0_0" dir="s" state="M"/>
    <connection from="-town_e.197" to="-town_e.246" fromLane="0" toLane="0" via=":town_e.246_0_0" dir="s" state="M"/>
    <connection from="-town_e.246" to="-town_e.295" fromLane="0" toLane="0" via=":town_e.197_0_0" dir="s" state="M"/>
    <connection from="-town_e.295" to="-town_e.344" fromLane="0" toLane="0" via=":town_e.147_0_0" dir="s" state="M"/>
    <connection from="-town_e.344" to="-town_e.393" fromLane="0" toLane="0" via=":town_e.98_0_0" dir="s" state="M"/>
    <connection from="-town_e.393" to="-town_e.442" fromLane="0" toLane="0" via=":town_e.49_0_0" dir="s" state="M"/>
    <connection from="-town_e.442" to="town_w" fromLane="0" toLane="0" via=":T1_0_0" dir="s" state="M"/>
    <connection from="-town_e.442" to="-ramp_s" fromLane="0" toLane="0" via=":T1_1_0" dir="l" state="m"/>
    <connection from="-town_e.49" to="-town_e.98" fromLane="0" toLane="0" via=":town_e.393_1_0" dir="s" state="M"/>
    <connection from="-town_e.98" to="-town_e.147" fromLane="0" toLane="0" via=":town_e.344_1_0" dir="s" state="M"/>
    <connection from="-town_w" to="-town_w.49" fromLane="0" toLane="0" via=":town_w.442_0_0" dir="s" state="M"/>
    <connection from="-town_w.147" to="-town_w.197" fromLane="0" toLane="0" via=":town_w.295_0_0" dir="s" state="M"/>
    <connection from="-town_w.197" to="-town_w.246" fromLane="0" toLane="0" via=":town_w.246_0_0" dir="s" state="M"/>
    <connection from="-town_w.246" to="-town_w.295" fromLane="0" toLane="0" via=":town_w.197_0_0" dir="s" state="M"/>
    <connection from="-town_w.295" to="-town_w.344" fromLane="0" toLane="0" via=":town_w.147_1_0" dir="s" state="M"/>
    <connection from="-town_w.344" to="-town_w.393" fromLane="0" toLane="0" via=":town_w.98_1_0" dir="s" state="M"/>
    <connection from="-town_w.393" to="-town_w.442" fromLane="0" toLane="0" via=":town_w.49_1_0" dir="s" state="M"/>
    <connection from="-town_w.442" to="-ramp_s" fromLane="0" toLane="0" via=":T1_4_0" dir="r" state="M"/>
    <connection from="-town_w.442" to="town_e" fromLane="0" toLane="0" via=":T1_5_0" dir="s" state="M"/>
    <connection from="-town_w.49" to="-town_w.98" fromLane="0" toLane="0" via=":town_w.393_0_0" dir="s" state="M"/>
    <connection from="-town_w.98" to="-town_w.147" fromLane="0" toLane="0" via=":town_w.344_0_0" dir="s" state="M"/>
    <connection from="loop_e" to="loop_e.49" fromLane="0" toLane="0" via=":loop_e.49_2_0" dir="s" state="M"/>
    <connection from="loop_e" to="loop_e.49" fromLane="1" toLane="1" via=":loop_e.49_2_1" dir="s" state="M"/>
    <connection from="loop_e.1028" to="loop_e.1077" fromLane="0" toLane="0" via=":loop_e.1077_0_0" dir="s" state="M"/>
    <connection from="loop_e.1028" to="loop_e.1077" fromLane="1" toLane="1" via=":loop_e.1077_0_1" dir="s" state="M"/>
    <connection from="loop_e.1077" to="loop_e.1125" fromLane="0" toLane="0" via=":loop_e.1125_0_0" dir="s" state="M"/>
    <connection from="loop_e.1077" to="loop_e.1125" fromLane="1" toLane="1" via=":loop_e.1125_0_1" dir="s" state="M"/>
    <connection from="loop_e.1125" to="loop_e.1174" fromLane="0" toLane="0" via=":loop_e.1174_0_0" dir="s" state="M"/>
    <connection from="loop_e.1125" to="loop_e.1174" fromLane="1" toLane="1" via=":loop_e.1174_0_1" dir="s" state="M"/>
    <connection from="loop_e.1174" to="loop_e.1223" fromLane="0" toLane="0" via=":loop_e.1223_0_0" dir="s" state="M"/>
    <connection from="loop_e.1174" to="loop_e.1223" fromLane="1" toLane="1" via=":loop_e.1223_0_1" dir="s" state="M"/>
    <connection from="loop_e.1223" to="loop_w" fromLane="0" toLane="0" via=":N_0_0" dir="s" state="M"/>
    <connection from="loop_e.1223" to="loop_w" fromLane="1" toLane="1" via=":N_0_1" dir="s" state="M"/>
    <connection from="loop_e.1223" to="-ramp_n" fromLane="1" toLane="0" via=":N_2_0" dir="l" state="m"/>
    <connection from="loop_e.147" to="loop_e.196" fromLane="0" toLane="0" via=":loop_e.196_2_0" dir="s" state="M"/>
    <connection from="loop_e.147" to="loop_e.196" fromLane="1" toLane="1" via=":loop_e.196_2_1" dir="s" state="M"/>
    <connection from="loop_e.196" to="loop_e.245" fromLane="0" toLane="0" via=":loop_e.245_2_0" dir="s" state="M"/>
    <connection from="loop_e.196" to="loop_e.245" fromLane="1" toLane="1" via=":loop_e.245_2_1" dir="s" state="M"/>
    <connection from="loop_e.245" to="loop_e.294" fromLane="0" toLane="0" via=":loop_e.294_2_0" dir="s" state="M"/>
    <connection from="loop_e.245" to="loop_e.294" fromLane="1" toLane="1" via=":loop_e.294_2_1" dir="s" state="M"/>
    <connection from="loop_e.294" to="loop_e.343" fromLane="0" toLane="0" via=":loop_e.343_2_0" dir="s" state="M"/>
    <connection from="loop_e.294" to="loop_e.343" fromLane="1" toLane="1" via=":loop_e.343_2_1" dir="s" state="M"/>
    <connection from="loop_e.343" to="loop_e.391" fromLane="0" toLane="0" via=":loop_e.391_2_0" dir="s" state="M"/>
    <connection from="loop_e.343" to="loop_e.391" fromLane="1" toLane="1" via=":loop_e.391_2_1" dir="s" state="M"/>
    <connection from="loop_e.391" to="loop_e.440" fromLane="0" toLane="0" via=":loop_e.440_2_0" dir="s" state="M"/>
    <connection from="loop_e.391" to="loop_e.440" fromLane="1" toLane="1" via=":loop_e.440_2_1" dir="s" state="M"/>
    <connection from="loop_e.440" to="loop_e.489" fromLane="0" toLane="0" via=":loop_e.489_2_0" dir="s" state="M"/>
    <connection from="loop_e.440" to="loop_e.489" fromLane="1" toLane="1" via=":loop_e.489_2_1" dir="s" state="M"/>
    <connection from="loop_e.489" to="loop_e.538" fromLane="0" toLane="0" via=":loop_e.538_2_0" dir="s" state="M"/>
    <connection from="loop_e.489" to="loop_e.538" fromLane="1" toLane="1" via=":loop_e.538_2_1" dir="s" state="M"/>
    <connection from="loop_e.49" to="loop_e.98" fromLane="0" toLane="0" via=":loop_e.98_2_0" dir="s" state="M"/>
    <connection from="loop_e.49" to="loop_e.98" fromLane="1" toLane="1" via=":loop_e.98_2_1" dir="s" state="M"/>
    <connection from="loop_e.538" to="loop_e.587" fromLane="0" toLane="0" via=":loop_e.587_2_0" dir="s" state="M"/>
    <connection from="loop_e.538" to="loop_e.587" fromLane="1" toLane="1" via=":loop_e.587_2_1" dir="s" state="M"/>
    <connection from="loop_e.587" to="loop_e.636" fromLane="0" toLane="0" via=":loop_e.636_2_0" dir="s" state="M"/>
    <connection from="loop_e.587" to="loop_e.636" fromLane="1" toLane="1" via=":loop_e.636_2_1" dir="s" state="M"/>
    <connection from="loop_e.636" to="loop_e.685" fromLane="0" toLane="0" via=":loop_e.685_2_0" dir="s" state="M"/>
    <connection from="loop_e.636" to="loop_e.685" fromLane="1" toLane="1" via=":loop_e.685_2_1" dir="s" state="M"/>
    <connection from="loop_e.685" to="loop_e.734" fromLane="0" toLane="0" via=":loop_e.734_0_0" dir="s" state="M"/>
    <connection from="loop_e.685" to="loop_e.734" fromLane="1" toLane="1" via=":loop_e.734_0_1" dir="s" state="M"/>
    <connection from="loop_e.734" to="loop_e.783" fromLane="0" toLane="0" via=":loop_e.783_0_0" dir="s" state="M"/>
    <connection from="loop_e.734" to="loop_e.783" fromLane="1" toLane="1" via=":loop_e.783_0_1" dir="s" state="M"/>
    <connection from="loop_e.783" to="loop_e.832" fromLane="0" toLane="0" via=":loop_e.832_0_0" dir="s" state="M"/>
    <connection from="loop_e.783" to="loop_e.832" fromLane="1" toLane="1" via=":loop_e.832_0_1" dir="s" state="M"/>
    <connection from="loop_e.832" to="loop_e.881" fromLane="0" toLane="0" via=":loop_e.881_0_0" dir="s" state="M"/>
    <connection from="loop_e.832" to="loop_e.881" fromLane="1" toLane="1" via=":loop_e.881_0_1" dir="s" state="M"/>
    <connection from="loop_e.881" to="loop_e.930" fromLane="0" toLane="0" via=":loop_e.930_0_0" dir="s" state="M"/>
    <connection from="loop_e.881" to="loop_e.930" fromLane="1" toLane="1" via=":loop_e.930_0_1" dir="s" state="M"/>
    <connection from="loop_e.930" to="loop_e.979" fromLane="0" toLane="0" via=":loop_e.979_0_0" dir="s" state="M"/>
    <connection from="loop_e.930" to="loop_e.979" fromLane="1" toLane="1" via=":loop_e.979_0_1" dir="s" state="M"/>
    <connection from="loop_e.979" to="loop_e.1028" fromLane="0" toLane="0" via=":loop_e.1028_0_0" dir="s" state="M"/>
    <connection from="loop_e.979" to="loop_e.1028" fromLane="1" toLane="1" via=":loop_e.1028_0_1" dir="s" state="M"/>
    <connection from="loop_e.98" to="loop_e.147" fromLane="0" toLane="0" via=":loop_e.147_2_0" dir="s" state="M"/>
    <connection from="loop_e.98" to="loop_e.147" fromLane="1" toLane="1" via=":loop_e.147_2_1" dir="s" state="M"/>
    <connection from="loop_w" to="loop_w.49" fromLane="0" toLane="0" via=":loop_w.49_0_0" dir="s" state="M"/>
    <connection from="loop_w" to="loop_w.49" fromLane="1" toLane="1" via=":loop_w.49_0_1" dir="s" state="M"/>
    <connection from="loop_w.1028" to="loop_w.1077" fromLane="0" toLane="0" via=":loop_w.1077_2_0" dir="s" state="M"/>
    <connection from="loop_w.1028" to="loop_w.1077" fromLane="1" toLane="1" via=":loop_w.1077_2_1" dir="s" state="M"/>
    <connection from="loop_w.1077" to="loop_w.1125" fromLane="0" toLane="0" via=":loop_w.1125_2_0" dir="s" state="M"/>
    <connection from="loop_w.1077" to="loop_w.1125" fromLane="1" toLane="1" via=":loop_w.1125_2_1" dir="s" state="M"/>
    <connection from="loop_w.1125" to="loop_w.1174" fromLane="0" toLane="0" via=":loop_w.1174_2_0" dir="s" state="M"/>
    <connection from="loop_w.1125" to="loop_w.1174" fromLane="1" toLane="1" via=":loop_w.1174_2_1" dir="s" state="M"/>
    <connection from="loop_w.1174" to="loop_w.1223" fromLane="0" toLane="0" via=":loop_w.1223_2_0" dir="s" state="M"/>
    <connection from="loop_w.1174" to="loop_w.1223" fromLane="1" toLane="1" via=":loop_w.1223_2_1" dir="s" state="M"/>
    <connection from="loop_w.1223" to="loop_e" fromLane="0" toLane="0" via=":S_5_0" dir="s" state="M"/>
    <connection from="loop_w.1223" to="loop_e" fromLane="1" toLane="1" via=":S_5_1" dir="s" state="M"/>
    <connection from="loop_w.1223" to="ramp_s" fromLane="1" toLane="0" via=":S_7_0" dir="l" state="m"/>
    <connection from="loop_w.147" to="loop_w.196" fromLane="0" toLane="0" via=":loop_w.196_0_0" dir="s" state="M"/>
    <connection from="loop_w.147" to="loop_w.196" fromLane="1" toLane="1" via=":loop_w.196_0_1" dir="s" state="M"/>
    <connection from="loop_w.196" to="loop_w.245" fromLane="0" toLane="0" via=":loop_w.245_0_0" dir="s" state="M"/>
    <connection from="loop_w.196" to="loop_w.245" fromLane="1" toLane="1" via=":loop_w.245_0_1" dir="s" state="M"/>
    <connection from="loop_w.245" to="loop_w.294" fromLane="0" toLane="0" via=":loop_w.294_0_0" dir="s" state="M"/>
    <connection from="loop_w.245" to="loop_w.294" fromLane="1" toLane="1" via=":loop_w.294_0_1" dir="s" state="M"/>
    <connection from="loop_w.294" to="loop_w.343" fromLane="0" toLane="0" via=":loop_w.343_0_0" dir="s" state="M"/>
    <connection from="loop_w.294" to="loop_w.343" fromLane="1" toLane="1" via=":loop_w.343_0_1" dir="s" state="M"/>
    <connection from="loop_w.343" to="loop_w.391" fromLane="0" toLane="0" via=":loop_w.391_0_0" dir="s" state="M"/>
    <connection from="loop_w.343" to="loop_w.391" fromLane="1" toLane="1" via=":loop_w.391_0_1" dir="s" state="M"/>
    <connection from="loop_w.391" to="loop_w.440" fromLane="0" toLane="0" via=":loop_w.440_0_0" dir="s" state="M"/>
    <connection from="loop_w.391" to="loop_w.440" fromLane="1" toLane="1" via=":loop_w.440_0_1" dir="s" state="M"/>
    <connection from="loop_w.440" to="loop_w.489" fromLane="0" toLane="0" via=":loop_w.489_0_0" dir="s" state="M"/>
    <connection from="loop_w.440" to="loop_w.489" fromLane="1" toLane="1" via=":loop_w.489_0_1" dir="s" state="M"/>
    <connection from="loop_w.489" to="loop_w.538" fromLane="0" toLane="0" via=":loop_w.538_0_0" dir="s" state="M"/>
    <connection from="loop_w.489" to="loop_w.538" fromLane="1" toLane="1" via=":loop_w.538_0_1" dir="s" state="M"/>
    <connection from="loop_w.49" to="loop_w.98" fromLane="0" toLane="0" via=":loop_w.98_0_0" dir="s" state="M"/>
    <connection from="loop_w.49" to="loop_w.98" fromLane="1" toLane="1" via=":loop_w.98_0_1" dir="s" state="M"/>
    <connection from="loop_w.538" to="loop_w.587" fromLane="0" toLane="0" via=":loop_w.587_0_0" dir="s" state="M"/>
    <connection from="loop_w.538" to="loop_w.587" fromLane="1" toLane="1" via=":loop_w.587_0_1" dir="s" state="M"/>
    <connection from="loop_w.587" to="loop_w.636" fromLane="0" toLane="0" via=":loop_w.636_0_0" dir="s" state="M"/>
    <connection from="loop_w.587" to="loop_w.636" fromLane="1" toLane="1" via=":loop_w.636_0_1" dir="s" state="M"/>
    <connection from="loop_w.636" to="loop_w.685" fromLane="0" toLane="0" via=":loop_w.685_0_0" dir="s" state="M"/>
    <connection from="loop_w.636" to="loop_w.685" fromLane="1" toLane="1" via=":loop_w.685_0_1" dir="s" state="M"/>
    <connection from="loop_w.685" to="loop_w.734" fromLane="0" toLane="0" via=":loop_w.734_0_0" dir="s" state="M"/>
    <connection from="loop_w.685" to="loop_w.734" fromLane="1" toLane="1" via=":loop_w.734_0_1" dir="s" state="M"/>
    <connection from="loop_w.734" to="loop_w.783" fromLane="0" toLane="0" via=":loop_w.783_2_0" dir="s" state="M"/>
    <connection from="loop_w.734" to="loop_w.783" fromLane="1" toLane="1" via=":loop_w.783_2_1" dir="s" state="M"/>
    <connection from="loop_w.783" to="loop_w.832" fromLane="0" toLane="0" via=":loop_w.832_2_0" dir="s" state="M"/>
    <connection from="loop_w.783" to="loop_w.832" fromLane="1" toLane="1" via=":loop_w.832_2_1" dir="s" state="M"/>
    <connection from="loop_w.832" to="loop_w.881" fromLane="0" toLane="0" via=":loop_w.881_2_0" dir="s" state="M"/>
    <connection from="loop_w.832" to="loop_w.881" fromLane="1" toLane="1" via=":loop_w.881_2_1" dir="s" state="M"/>
    <connection from="loop_w.881" to="loop_w.930" fromLane="0" toLane="0" via=":loop_w.930_2_0" dir="s" state="M"/>
    <connection from="loop_w.881" to="loop_w.930" fromLane="1" toLane="1" via=":loop_w.930_2_1" dir="s" state="M"/>
    <connection from="loop_w.930" to="loop_w.979" fromLane="0" toLane="0" via=":loop_w.979_2_0" dir="s" state="M"/>
    <connection from="loop_w.930" to="loop_w.979" fromLane="1" toLane="1" via=":loop_w.979_2_1" dir="s" state="M"/>
    <connection from="loop_w.979" to="loop_w.1028" fromLane="0" toLane="0" via=":loop_w.1028_2_0" dir="s" state="M"/>
    <connection from="loop_w.979" to="loop_w.1028" fromLane="1" toLane="1" via=":loop_w.1028_2_1" dir="s" state="M"/>
    <connection from="loop_w.98" to="loop_w.147" fromLane="0" toLane="0" via=":loop_w.147_0_0" dir="s" state="M"/>
    <connection from="loop_w.98" to="loop_w.147" fromLane="1" toLane="1" via=":loop_w.147_0_1" dir="s" state="M"/>
    <connection from="ramp_n" to="ramp_n.50" fromLane="0" toLane="0" via=":ramp_n.50_1_0" dir="s" state="M"/>
    <connection from="ramp_n.100" to="-loop_e" fromLane="0" toLane="0" via=":N_3_0" dir="r" state="m"/>
    <connection from="ramp_n.100" to="loop_w" fromLane="0" toLane="1" via=":N_4_0" dir="l" state="m"/>
    <connection from="ramp_n.50" to="ramp_n.100" fromLane="0" toLane="0" via=":ramp_n.100_1_0" dir="s" state="M"/>
    <connection from="ramp_s" to="ramp_s.50" fromLane="0" toLane="0" via=":ramp_s.50_1_0" dir="s" state="M"/>
    <connection from="ramp_s.100" to="town_e" fromLane="0" toLane="0" via=":T1_2_0" dir="r" state="m"/>
    <connection from="ramp_s.100" to="town_w" fromLane="0" toLane="0" via=":T1_3_0" dir="l" state="m"/>
    <connection from="ramp_s.50" to="ramp_s.100" fromLane="0" toLane="0" via=":ramp_s.100_1_0" dir="s" state="M"/>
    <connection from="town_e" to="town_e.49" fromLane="0" toLane="0" via=":town_e.49_1_0" dir="s" state="M"/>
    <connection from="town_e.147" to="town_e.197" fromLane="0" toLane="0" via=":town_e.197_1_0" dir="s" state="M"/>
    <connection from="town_e.197" to="town_e.246" fromLane="0" toLane="0" via=":town_e.246_1_0" dir="s" state="M"/>
    <connection from="town_e.246" to="town_e.295" fromLane="0" toLane="0" via=":town_e.295_1_0" dir="s" state="M"/>
    <connection from="town_e.295" to="town_e.344" fromLane="0" toLane="0" via=":town_e.344_0_0" dir="s" state="M"/>
    <connection from="town_e.344" to="town_e.393" fromLane="0" toLane="0" via=":town_e.393_0_0" dir="s" state="M"/>
    <connection from="town_e.393" to="town_e.442" fromLane="0" toLane="0" via=":town_e.442_0_0" dir="s" state="M"/>
    <connection from="town_e.442" to="ramp_n" fromLane="0" toLane="0" via=":T2_2_0" dir="r" state="M"/>
    <connection from="town_e.442" to="-town_w" fromLane="0" toLane="0" via=":T2_3_0" dir="s" state="M"/>
    <connection from="town_e.49" to="town_e.98" fromLane="0" toLane="0" via=":town_e.98_1_0" dir="s" state="M"/>
    <connection from="town_e.98" to="town_e.147" fromLane="0" toLane="0" via=":town_e.147_1_0" dir="s" state="M"/>
    <connection from="town_w" to="town_w.49" fromLane="0" toLane="0" via=":town_w.49_0_0" dir="s" state="M"/>
    <connection from="town_w.147" to="town_w.197" fromLane="0" toLane="0" via=":town_w.197_1_0" dir="s" state="M"/>
    <connection from="town_w.197" to="town_w.246" fromLane="0" toLane="0" via=":town_w.246_1_0" dir="s" state="M"/>
    <connection from="town_w.246" to="town_w.295" fromLane="0" toLane="0" via=":town_w.295_1_0" dir="s" state="M"/>
    <connection from="town_w.295" to="town_w.344" fromLane="0" toLane="0" via=":town_w.344_1_0" dir="s" state="M"/>
    <connection from="town_w.344" to="town_w.393" fromLane="0" toLane="0" via=":town_w.393_1_0" dir="s" state="M"/>
    <connection from="town_w.393" to="town_w.442" fromLane="0" toLane="0" via=":town_w.442_1_0" dir="s" state="M"/>
    <connection from="town_w.442" to="-town_e" fromLane="0" toLane="0" via=":T2_4_0" dir="s" state="M"/>
    <connection from="town_w.442" to="ramp_n" fromLane="0" toLane="0" via=":T2_5_0" dir="l" state="m"/>
    <connection from="town_w.49" to="town_w.98" fromLane="0" toLane="0" via=":town_w.98_0_0" dir="s" state="M"/>
    <connection from="town_w.98" to="town_w.147" fromLane="0" toLane="0" via=":town_w.147_0_0" dir="s" state="M"/>

    <connection from=":N_0" to="loop_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_0" to="loop_w" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":N_2" to="-ramp_n" fromLane="0" toLane="0" via=":N_8_0" dir="l" state="m"/>
    <connection from=":N_8" to="-ramp_n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":N_3" to="-loop_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N_4" to="loop_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":N_5" to="-ramp_n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N_6" to="-loop_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_6" to="-loop_e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S_0" to="-loop_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S_1" to="loop_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":S_2" to="ramp_s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S_3" to="-loop_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_3" to="-loop_w" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S_5" to="loop_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_5" to="loop_e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S_7" to="ramp_s" fromLane="0" toLane="0" via=":S_8_0" dir="l" state="m"/>
    <connection from=":S_8" to="ramp_s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T1_0" to="town_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1" to="-ramp_s" fromLane="0" toLane="0" via=":T1_6_0" dir="l" state="m"/>
    <connection from=":T1_6" to="-ramp_s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T1_2" to="town_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T1_3" to="town_w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T1_4" to="-ramp_s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T1_5" to="town_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_0" to="-town_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T2_1" to="-town_e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T2_2" to="ramp_n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T2_3" to="-town_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_4" to="-town_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_5" to="ramp_n" fromLane="0" toLane="0" via=":T2_6_0" dir="l" state="m"/>
    <connection from=":T2_6" to="ramp_n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":loop_e.1028_0" to="loop_e.1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1028_0" to="loop_e.1028" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1028_2" to="-loop_e.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1028_2" to="-loop_e.245" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1077_0" to="loop_e.1077" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1077_0" to="loop_e.1077" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1077_2" to="-loop_e.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1077_2" to="-loop_e.196" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1125_0" to="loop_e.1125" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1125_0" to="loop_e.1125" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1125_2" to="-loop_e.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1125_2" to="-loop_e.147" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1174_0" to="loop_e.1174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1174_0" to="loop_e.1174" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1174_2" to="-loop_e.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1174_2" to="-loop_e.98" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1223_0" to="loop_e.1223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1223_0" to="loop_e.1223" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.1223_2" to="-loop_e.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.1223_2" to="-loop_e.49" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.147_0" to="-loop_e.1125" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.147_0" to="-loop_e.1125" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.147_2" to="loop_e.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.147_2" to="loop_e.147" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.196_0" to="-loop_e.1077" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.196_0" to="-loop_e.1077" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.196_2" to="loop_e.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.196_2" to="loop_e.196" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.245_0" to="-loop_e.1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.245_0" to="-loop_e.1028" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.245_2" to="loop_e.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.245_2" to="loop_e.245" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.294_0" to="-loop_e.979" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.294_0" to="-loop_e.979" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.294_2" to="loop_e.294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.294_2" to="loop_e.294" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.343_0" to="-loop_e.930" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.343_0" to="-loop_e.930" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.343_2" to="loop_e.343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.343_2" to="loop_e.343" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.391_0" to="-loop_e.881" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.391_0" to="-loop_e.881" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.391_2" to="loop_e.391" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.391_2" to="loop_e.391" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.440_0" to="-loop_e.832" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.440_0" to="-loop_e.832" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.440_2" to="loop_e.440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.440_2" to="loop_e.440" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.489_0" to="-loop_e.783" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.489_0" to="-loop_e.783" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.489_2" to="loop_e.489" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.489_2" to="loop_e.489" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.49_0" to="-loop_e.1223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.49_0" to="-loop_e.1223" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.49_2" to="loop_e.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.49_2" to="loop_e.49" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.538_0" to="-loop_e.734" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.538_0" to="-loop_e.734" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.538_2" to="loop_e.538" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.538_2" to="loop_e.538" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.587_0" to="-loop_e.685" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.587_0" to="-loop_e.685" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.587_2" to="loop_e.587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.587_2" to="loop_e.587" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.636_0" to="-loop_e.636" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.636_0" to="-loop_e.636" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.636_2" to="loop_e.636" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.636_2" to="loop_e.636" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.685_0" to="-loop_e.587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.685_0" to="-loop_e.587" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.685_2" to="loop_e.685" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.685_2" to="loop_e.685" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.734_0" to="loop_e.734" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.734_0" to="loop_e.734" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.734_2" to="-loop_e.538" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.734_2" to="-loop_e.538" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.783_0" to="loop_e.783" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.783_0" to="loop_e.783" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.783_2" to="-loop_e.489" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.783_2" to="-loop_e.489" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.832_0" to="loop_e.832" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.832_0" to="loop_e.832" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.832_2" to="-loop_e.440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.832_2" to="-loop_e.440" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.881_0" to="loop_e.881" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.881_0" to="loop_e.881" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.881_2" to="-loop_e.391" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.881_2" to="-loop_e.391" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.930_0" to="loop_e.930" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.930_0" to="loop_e.930" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.930_2" to="-loop_e.343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.930_2" to="-loop_e.343" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.979_0" to="loop_e.979" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.979_0" to="loop_e.979" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.979_2" to="-loop_e.294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.979_2" to="-loop_e.294" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.98_0" to="-loop_e.1174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.98_0" to="-loop_e.1174" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_e.98_2" to="loop_e.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_e.98_2" to="loop_e.98" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1028_0" to="-loop_w.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1028_0" to="-loop_w.245" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1028_2" to="loop_w.1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1028_2" to="loop_w.1028" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1077_0" to="-loop_w.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1077_0" to="-loop_w.196" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1077_2" to="loop_w.1077" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1077_2" to="loop_w.1077" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1125_0" to="-loop_w.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1125_0" to="-loop_w.147" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1125_2" to="loop_w.1125" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1125_2" to="loop_w.1125" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1174_0" to="-loop_w.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1174_0" to="-loop_w.98" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1174_2" to="loop_w.1174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1174_2" to="loop_w.1174" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1223_0" to="-loop_w.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1223_0" to="-loop_w.49" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.1223_2" to="loop_w.1223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.1223_2" to="loop_w.1223" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.147_0" to="loop_w.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.147_0" to="loop_w.147" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.147_2" to="-loop_w.1125" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.147_2" to="-loop_w.1125" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.196_0" to="loop_w.196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.196_0" to="loop_w.196" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.196_2" to="-loop_w.1077" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.196_2" to="-loop_w.1077" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.245_0" to="loop_w.245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.245_0" to="loop_w.245" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.245_2" to="-loop_w.1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.245_2" to="-loop_w.1028" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.294_0" to="loop_w.294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.294_0" to="loop_w.294" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.294_2" to="-loop_w.979" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.294_2" to="-loop_w.979" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.343_0" to="loop_w.343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.343_0" to="loop_w.343" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.343_2" to="-loop_w.930" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.343_2" to="-loop_w.930" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.391_0" to="loop_w.391" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.391_0" to="loop_w.391" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.391_2" to="-loop_w.881" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.391_2" to="-loop_w.881" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.440_0" to="loop_w.440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.440_0" to="loop_w.440" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.440_2" to="-loop_w.832" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.440_2" to="-loop_w.832" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.489_0" to="loop_w.489" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.489_0" to="loop_w.489" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.489_2" to="-loop_w.783" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.489_2" to="-loop_w.783" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.49_0" to="loop_w.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.49_0" to="loop_w.49" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.49_2" to="-loop_w.1223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.49_2" to="-loop_w.1223" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.538_0" to="loop_w.538" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.538_0" to="loop_w.538" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.538_2" to="-loop_w.734" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.538_2" to="-loop_w.734" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.587_0" to="loop_w.587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.587_0" to="loop_w.587" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.587_2" to="-loop_w.685" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.587_2" to="-loop_w.685" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.636_0" to="loop_w.636" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.636_0" to="loop_w.636" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.636_2" to="-loop_w.636" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.636_2" to="-loop_w.636" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.685_0" to="loop_w.685" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.685_0" to="loop_w.685" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.685_2" to="-loop_w.587" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.685_2" to="-loop_w.587" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.734_0" to="loop_w.734" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.734_0" to="loop_w.734" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.734_2" to="-loop_w.538" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.734_2" to="-loop_w.538" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.783_0" to="-loop_w.489" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.783_0" to="-loop_w.489" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.783_2" to="loop_w.783" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.783_2" to="loop_w.783" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.832_0" to="-loop_w.440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.832_0" to="-loop_w.440" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.832_2" to="loop_w.832" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.832_2" to="loop_w.832" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.881_0" to="-loop_w.391" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.881_0" to="-loop_w.391" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.881_2" to="loop_w.881" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.881_2" to="loop_w.881" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.930_0" to="-loop_w.343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.930_0" to="-loop_w.343" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.930_2" to="loop_w.930" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.930_2" to="loop_w.930" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.979_0" to="-loop_w.294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.979_0" to="-loop_w.294" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.979_2" to="loop_w.979" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.979_2" to="loop_w.979" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.98_0" to="loop_w.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.98_0" to="loop_w.98" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":loop_w.98_2" to="-loop_w.1174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":loop_w.98_2" to="-loop_w.1174" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ramp_n.100_0" to="-ramp_n.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ramp_n.100_1" to="ramp_n.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ramp_n.50_0" to="-ramp_n.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ramp_n.50_1" to="ramp_n.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ramp_s.100_0" to="-ramp_s.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ramp_s.100_1" to="ramp_s.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ramp_s.50_0" to="-ramp_s.100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ramp_s.50_1" to="ramp_s.50" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.147_0" to="-town_e.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.147_1" to="town_e.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.197_0" to="-town_e.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.197_1" to="town_e.197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.246_0" to="-town_e.246" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.246_1" to="town_e.246" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.295_0" to="-town_e.197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.295_1" to="town_e.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.344_0" to="town_e.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.344_1" to="-town_e.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.393_0" to="town_e.393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.393_1" to="-town_e.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.442_0" to="town_e.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.442_1" to="-town_e.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.49_0" to="-town_e.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.49_1" to="town_e.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.98_0" to="-town_e.393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_e.98_1" to="town_e.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.147_0" to="town_w.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.147_1" to="-town_w.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.197_0" to="-town_w.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.197_1" to="town_w.197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.246_0" to="-town_w.246" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.246_1" to="town_w.246" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.295_0" to="-town_w.197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.295_1" to="town_w.295" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.344_0" to="-town_w.147" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.344_1" to="town_w.344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.393_0" to="-town_w.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.393_1" to="town_w.393" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.442_0" to="-town_w.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.442_1" to="town_w.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.49_0" to="town_w.49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.49_1" to="-town_w.442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.98_0" to="town_w.98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":town_w.98_1" to="-town_w.393" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
