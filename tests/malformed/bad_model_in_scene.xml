<world><group><models><model file="word.3d"/></models></group></world>
