<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="Tb" x="200.000" y="0.000" z="0.000" type="priority"/>
    <node id="Tt" x="200.000" y="300.000" z="0.000" type="priority"/>
    <node id="west.49" x="150.903" y="0.000" z="0.000" type="priority"/>
    <node id="west.98" x="101.806" y="0.000" z="0.000" type="priority"/>
    <node id="west.147" x="52.709" y="0.000" z="0.000" type="priority"/>
    <node id="west.196" x="4.682" y="4.140" z="0.000" type="priority"/>
    <node id="west.245" x="0.000" y="51.940" z="0.000" type="priority"/>
    <node id="west.295" x="0.000" y="101.034" z="0.185" type="priority"/>
    <node id="west.344" x="0.000" y="150.000" z="3.000" type="priority"/>
    <node id="west.393" x="0.000" y="198.966" z="0.185" type="priority"/>
    <node id="west.442" x="0.000" y="248.060" z="0.000" type="priority"/>
    <node id="west.491" x="4.682" y="295.860" z="0.000" type="priority"/>
    <node id="west.540" x="52.709" y="300.000" z="0.000" type="priority"/>
    <node id="west.589" x="101.806" y="300.000" z="0.000" type="priority"/>
    <node id="west.638" x="150.903" y="300.000" z="0.000" type="priority"/>
    <node id="east.49" x="249.097" y="0.000" z="0.000" type="priority"/>
    <node id="east.98" x="298.194" y="0.000" z="0.000" type="priority"/>
    <node id="east.147" x="347.291" y="0.000" z="0.000" type="priority"/>
    <node id="east.196" x="395.318" y="4.140" z="0.000" type="priority"/>
    <node id="east.245" x="400.000" y="51.940" z="0.000" type="priority"/>
    <node id="east.295" x="400.000" y="101.034" z="0.185" type="priority"/>
    <node id="east.344" x="400.000" y="150.000" z="3.000" type="priority"/>
    <node id="east.393" x="400.000" y="198.966" z="0.185" type="priority"/>
    <node id="east.442" x="400.000" y="248.060" z="0.000" type="priority"/>
    <node id="east.491" x="395.318" y="295.860" z="0.000" type="priority"/>
    <node id="east.540" x="347.291" y="300.000" z="0.000" type="priority"/>
    <node id="east.589" x="298.194" y="300.000" z="0.000" type="priority"/>
    <node id="east.638" x="249.097" y="300.000" z="0.000" type="priority"/>
    <node id="mid.43" x="200.000" y="42.896" z="0.000" type="priority"/>
    <node id="mid.86" x="200.000" y="85.791" z="0.000" type="priority"/>
    <node id="mid.129" x="200.000" y="128.557" z="2.788" type="priority"/>
    <node id="mid.172" x="200.000" y="171.443" z="2.788" type="priority"/>
    <node id="mid.214" x="200.000" y="214.209" z="0.000" type="priority"/>
    <node id="mid.257" x="200.000" y="257.104" z="0.000" type="priority"/>
</nodes>
