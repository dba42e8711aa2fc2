<world><group><models><model file="ok.3d"><texture file="pnm_number.ppm"/></model></models></group></world>
