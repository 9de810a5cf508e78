<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="eb0" x="0.000" y="-9.000" z="0.000" type="priority"/>
    <node id="eb_off" x="250.000" y="-9.000" z="0.000" type="priority"/>
    <node id="eb_on" x="700.000" y="-9.000" z="0.000" type="priority"/>
    <node id="eb1" x="2700.000" y="1291.000" z="0.000" type="priority"/>
    <node id="wb0" x="2700.000" y="1309.000" z="0.000" type="priority"/>
    <node id="wb_off" x="2500.000" y="1309.000" z="0.000" type="priority"/>
    <node id="wb_on" x="2050.000" y="1309.000" z="0.000" type="priority"/>
    <node id="wb1" x="0.000" y="9.000" z="0.000" type="priority"/>
    <node id="s1" x="420.000" y="-70.000" z="0.000" type="priority"/>
    <node id="s2" x="540.000" y="-70.000" z="0.000" type="priority"/>
    <node id="s3" x="420.000" y="-220.000" z="0.000" type="priority"/>
    <node id="s4" x="540.000" y="-220.000" z="0.000" type="priority"/>
    <node id="n1" x="2330.000" y="1370.000" z="0.000" type="priority"/>
    <node id="n2" x="2210.000" y="1370.000" z="0.000" type="priority"/>
    <node id="n3" x="2330.000" y="1520.000" z="0.000" type="priority"/>
    <node id="n4" x="2210.000" y="1520.000" z="0.000" type="priority"/>
</nodes>
