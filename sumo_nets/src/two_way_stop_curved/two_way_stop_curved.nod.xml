<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="west_end" x="10.00" y="150.00"/>
    <node id="stop_allway" x="201.77" y="150.00" type="allway_stop"/>
    <node id="stop_prio" x="393.54" y="150.00" type="priority_stop"/>
    <node id="east_end" x="585.31" y="150.00"/>
    <node id="a_south" x="249.71" y="62.24"/>
    <node id="a_north" x="153.83" y="237.76"/>
    <node id="p_south" x="345.60" y="62.24"/>
    <node id="p_north" x="441.48" y="237.76"/>
</nodes>
