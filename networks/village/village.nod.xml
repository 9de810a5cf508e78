<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="Tw" x="0.000" y="90.000" z="0.000" type="priority"/>
    <node id="Te" x="260.000" y="80.000" z="0.000" type="priority"/>
</nodes>
