<world><group><models><model file="ok.3d"><texture file="nope.png"/></model></models></group></world>
