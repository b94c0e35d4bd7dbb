<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="256.79" y="270.25" type="priority_stop"/>
    <node id="J01" x="268.61" y="394.43" type="priority_stop"/>
    <node id="J02" x="233.47" y="578.73" type="priority_stop"/>
    <node id="J10" x="467.14" y="230.16" type="traffic_light"/>
    <node id="J11" x="433.41" y="413.29" type="priority"/>
    <node id="J12" x="439.92" y="568.59" type="traffic_light"/>
    <node id="J20" x="608.20" y="270.43" type="traffic_light"/>
    <node id="J21" x="609.13" y="387.15" type="priority_stop"/>
    <node id="J22" x="623.74" y="598.43" type="traffic_light"/>
    <node id="J30" x="798.28" y="229.07" type="traffic_light"/>
    <node id="J31" x="802.33" y="367.54" type="priority"/>
    <node id="J32" x="778.40" y="567.67" type="traffic_light"/>
    <node id="W0" x="136.79" y="270.25"/>
    <node id="E0" x="918.28" y="229.07"/>
    <node id="W1" x="148.61" y="394.43"/>
    <node id="E1" x="922.33" y="367.54"/>
    <node id="W2" x="113.47" y="578.73"/>
    <node id="E2" x="898.40" y="567.67"/>
    <node id="S0" x="256.79" y="150.25"/>
    <node id="N0" x="233.47" y="698.73"/>
    <node id="S1" x="467.14" y="110.16"/>
    <node id="N1" x="439.92" y="688.59"/>
    <node id="S2" x="608.20" y="150.43"/>
    <node id="N2" x="623.74" y="718.43"/>
    <node id="S3" x="798.28" y="109.07"/>
    <node id="N3" x="778.40" y="687.67"/>
</nodes>
