<world><group><models><model file="ok.3d"><texture file="pgm_truncated.pgm"/></model></models></group></world>
