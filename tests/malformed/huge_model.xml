<world><group><models><model file="huge_count.3d"/></models></group></world>
