<world><group><models><model file="nope.3d"/></models></group></world>
