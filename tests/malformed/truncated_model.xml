<world><group><models><model file="truncated.3d"/></models></group></world>
