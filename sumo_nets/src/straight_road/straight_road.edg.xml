<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="road" from="r0" to="r1" numLanes="1" speed="13.89"/>
    <edge id="-road" from="r1" to="r0" numLanes="1" speed="13.89"/>
</edges>
