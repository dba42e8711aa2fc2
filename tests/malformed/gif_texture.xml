<world><group><models><model file="ok.3d"><texture file="texture.gif"/></model></models></group></world>
