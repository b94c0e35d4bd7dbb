<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="west_end" x="0.00" y="150.00"/>
    <node id="stop_allway" x="200.00" y="150.00" type="allway_stop"/>
    <node id="stop_prio" x="400.00" y="150.00" type="priority_stop"/>
    <node id="east_end" x="600.00" y="150.00"/>
    <node id="a_south" x="200.00" y="50.00"/>
    <node id="a_north" x="200.00" y="250.00"/>
    <node id="p_south" x="400.00" y="50.00"/>
    <node id="p_north" x="400.00" y="250.00"/>
</nodes>
