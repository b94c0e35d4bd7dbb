<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="p0" x="0.00" y="50.00"/>
    <node id="p1" x="150.00" y="50.00"/>
    <node id="p2" x="178.40" y="78.40"/>
    <node id="p3" x="178.40" y="158.40"/>
    <node id="p4" x="240.00" y="220.00"/>
    <node id="p5" x="320.00" y="220.00"/>
    <node id="p6" x="438.40" y="338.40"/>
    <node id="p7" x="438.40" y="438.40"/>
</nodes>
