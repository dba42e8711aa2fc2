<!DOCTYPE world [<!ENTITY secret SYSTEM "file:///etc/passwd">]>
<world><group name="&secret;">&secret;</group></world>
