<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="Tb" x="200.000" y="0.000" z="0.000" type="priority"/>
    <node id="Tt" x="200.000" y="300.000" z="0.000" type="priority"/>
</nodes>
