<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="r0" x="0.00" y="50.00"/>
    <node id="r1" x="1000.00" y="50.00"/>
</nodes>
