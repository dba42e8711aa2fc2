<world><group><models><model file="ok.3d" fiel="x"/></models></group></world>
