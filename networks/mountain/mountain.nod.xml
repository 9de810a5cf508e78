<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="S" x="450.000" y="0.000" z="25.000" type="priority"/>
    <node id="N" x="450.000" y="500.000" z="25.000" type="priority"/>
    <node id="T1" x="450.000" y="150.000" z="25.000" type="priority"/>
    <node id="T2" x="450.000" y="350.000" z="25.000" type="priority"/>
</nodes>
