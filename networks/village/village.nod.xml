<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="Tw" x="0.000" y="90.000" z="0.000" type="priority"/>
    <node id="Te" x="260.000" y="80.000" z="0.000" type="priority"/>
    <node id="south.47" x="-0.000" y="43.371" z="0.000" type="priority"/>
    <node id="south.93" x="8.480" y="0.542" z="0.000" type="priority"/>
    <node id="south.140" x="55.057" y="-0.000" z="0.000" type="priority"/>
    <node id="south.187" x="101.686" y="-0.000" z="0.000" type="priority"/>
    <node id="south.233" x="148.314" y="-0.000" z="0.000" type="priority"/>
    <node id="south.280" x="194.943" y="-0.000" z="0.000" type="priority"/>
    <node id="south.326" x="241.572" y="-0.000" z="0.000" type="priority"/>
    <node id="south.373" x="260.000" y="33.371" z="0.000" type="priority"/>
    <node id="north.45" x="0.000" y="134.967" z="0.000" type="priority"/>
    <node id="north.90" x="5.489" y="178.040" z="0.000" type="priority"/>
    <node id="north.135" x="49.643" y="174.350" z="0.000" type="priority"/>
    <node id="north.180" x="94.087" y="167.512" z="0.000" type="priority"/>
    <node id="north.225" x="138.531" y="160.675" z="0.000" type="priority"/>
    <node id="north.270" x="182.975" y="153.837" z="0.000" type="priority"/>
    <node id="north.315" x="227.419" y="147.000" z="0.000" type="priority"/>
    <node id="north.360" x="258.531" y="124.943" z="0.000" type="priority"/>
    <node id="mid.43" x="43.403" y="92.335" z="0.000" type="priority"/>
    <node id="mid.87" x="86.849" y="93.594" z="0.000" type="priority"/>
    <node id="mid.130" x="130.306" y="92.987" z="0.000" type="priority"/>
    <node id="mid.174" x="173.681" y="90.229" z="0.000" type="priority"/>
    <node id="mid.217" x="216.901" y="85.636" z="0.000" type="priority"/>
</nodes>
