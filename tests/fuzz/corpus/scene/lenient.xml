<world> <>
<group><transform><rotate angle=-90 x="1" y="0" z="0" /></transform><models><model file="m.3d"/></models></group></world>
