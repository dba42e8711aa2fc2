<world><group><models><model file="ok.3d"><texture file="ppm_truncated.ppm"/></model></models></group></world>
