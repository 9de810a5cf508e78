<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T22:11:24.145769+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="tests/golden/tee.nod.xml"/>
        <edge-files value="tests/golden/tee.edg.xml"/>
    </input>

    <output>
        <output-file value="tests/golden/tee.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-120.00,0.00,120.00,120.00" origBoundary="-120.00,0.00,120.00,120.00" projParameter="!"/>

    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="6.81" length="9.25" width="3.50" shape="-0.85,10.84 -1.41,8.39 -2.60,6.65 -4.45,5.60 -6.93,5.25"/>
    </edge>
    <edge id=":b_1" function="internal">
        <lane id=":b_1_0" index="0" speed="8.42" length="17.73" width="3.50" shape="-0.85,10.84 -0.68,5.31 0.89,1.49 3.87,-0.64 8.25,-1.07"/>
    </edge>
    <edge id=":b_2" function="internal">
        <lane id=":b_2_0" index="0" speed="6.88" length="11.41" width="3.50" shape="7.96,2.42 5.36,2.74 3.61,4.20 2.70,6.80 2.64,10.55"/>
    </edge>
    <edge id=":b_3" function="internal">
        <lane id=":b_3_0" index="0" speed="13.89" length="14.91" width="3.50" shape="7.96,2.42 -6.93,1.75"/>
    </edge>
    <edge id=":b_4" function="internal">
        <lane id=":b_4_0" index="0" speed="13.89" length="15.86" width="3.50" shape="-6.93,-5.25 -1.94,-4.65 1.75,-3.31 4.89,-1.90 8.25,-1.07"/>
    </edge>
    <edge id=":b_5" function="internal">
        <lane id=":b_5_0" index="0" speed="9.08" length="4.15" width="3.50" shape="-6.93,-1.75 -3.13,-0.98 -2.91,-0.81"/>
    </edge>
    <edge id=":b_6" function="internal">
        <lane id=":b_6_0" index="0" speed="9.08" length="13.17" width="3.50" shape="-2.91,-0.81 -0.27,1.33 1.65,5.17 2.64,10.55"/>
    </edge>

    <edge id="ab" from="a" to="b" priority="-1">
        <lane id="ab_0" index="0" speed="13.89" length="113.07" width="3.50" shape="-120.00,-5.25 -6.93,-5.25"/>
        <lane id="ab_1" index="1" speed="13.89" length="113.07" width="3.50" shape="-120.00,-1.75 -6.93,-1.75"/>
    </edge>
    <edge id="ba" from="b" to="a" priority="-1">
        <lane id="ba_0" index="0" speed="13.89" length="113.07" width="3.50" shape="-6.93,5.25 -120.00,5.25"/>
        <lane id="ba_1" index="1" speed="13.89" length="113.07" width="3.50" shape="-6.93,1.75 -120.00,1.75"/>
    </edge>
    <edge id="bc" from="b" to="c" priority="-1">
        <lane id="bc_0" index="0" speed="13.89" length="112.28" width="3.50" shape="8.25,-1.07 120.15,8.26"/>
    </edge>
    <edge id="bd" from="b" to="d" priority="-1">
        <lane id="bd_0" index="0" speed="13.89" length="109.68" width="3.50" shape="2.64,10.55 11.74,119.85"/>
    </edge>
    <edge id="cb" from="c" to="b" priority="-1">
        <lane id="cb_0" index="0" speed="13.89" length="112.28" width="3.50" shape="119.85,11.74 7.96,2.42"/>
    </edge>
    <edge id="db" from="d" to="b" priority="-1">
        <lane id="db_0" index="0" speed="13.89" length="109.68" width="3.50" shape="8.26,120.15 -0.85,10.84"/>
    </edge>

    <junction id="a" type="dead_end" x="-120.00" y="0.00" incLanes="ba_0 ba_1" intLanes="" shape="-120.00,0.00 -120.00,7.00 -120.00,0.00"/>
    <junction id="b" type="priority" x="0.00" y="0.00" incLanes="db_0 cb_0 ab_0 ab_1" intLanes=":b_0_0 :b_1_0 :b_2_0 :b_3_0 :b_4_0 :b_6_0" shape="-2.60,10.99 4.38,10.40 4.32,8.41 4.52,6.79 4.96,5.56 5.66,4.71 6.61,4.24 7.82,4.16 8.40,-2.81 5.07,-3.35 2.67,-4.19 0.75,-5.15 -1.18,-6.06 -3.58,-6.74 -6.93,-7.00 -6.93,7.00 -4.67,7.44 -3.85,8.00 -3.23,8.77 -2.81,9.77">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="c" type="dead_end" x="120.00" y="10.00" incLanes="bc_0" intLanes="" shape="120.00,10.00 120.29,6.51 120.00,10.00"/>
    <junction id="d" type="dead_end" x="10.00" y="120.00" incLanes="bd_0" intLanes="" shape="10.00,120.00 13.49,119.71 10.00,120.00"/>

    <junction id=":b_6_0" type="internal" x="-2.91" y="-0.81" incLanes=":b_5_0 cb_0" intLanes=":b_1_0 :b_2_0 :b_3_0"/>

    <connection from="ab" to="bc" fromLane="0" toLane="0" via=":b_4_0" dir="s" state="M"/>
    <connection from="ab" to="bd" fromLane="1" toLane="0" via=":b_5_0" dir="l" state="m"/>
    <connection from="cb" to="bd" fromLane="0" toLane="0" via=":b_2_0" dir="r" state="M"/>
    <connection from="cb" to="ba" fromLane="0" toLane="1" via=":b_3_0" dir="s" state="M"/>
    <connection from="db" to="ba" fromLane="0" toLane="0" via=":b_0_0" dir="r" state="M"/>
    <connection from="db" to="bc" fromLane="0" toLane="0" via=":b_1_0" dir="l" state="m"/>

    <connection from=":b_0" to="ba" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":b_1" to="bc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":b_2" to="bd" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":b_3" to="ba" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b_4" to="bc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_5" to="bd" fromLane="0" toLane="0" via=":b_6_0" dir="l" state="m"/>
    <connection from=":b_6" to="bd" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
