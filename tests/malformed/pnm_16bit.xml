<world><group><models><model file="ok.3d"><texture file="pnm_16bit.ppm"/></model></models></group></world>
