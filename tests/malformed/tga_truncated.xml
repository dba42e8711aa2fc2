<world><group><models><model file="ok.3d"><texture file="tga_truncated.tga"/></model></models></group></world>
