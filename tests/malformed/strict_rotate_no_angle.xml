<world><group><transform><rotate x="0" y="1" z="0"/></transform><models><model file="ok.3d"/></models></group></world>
