<?xml version="1.0" encoding="SHIFT_JIS"?>
<!-- bytes that are not Shift JIS: the conversion fails -->
<world></world>
