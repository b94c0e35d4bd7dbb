<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="C" x="250.00" y="250.00" type="traffic_light"/>
    <node id="N" x="250.00" y="450.00"/>
    <node id="E" x="450.00" y="250.00"/>
    <node id="S" x="250.00" y="50.00"/>
    <node id="W" x="50.00" y="250.00"/>
</nodes>
