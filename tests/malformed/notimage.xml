<world><group><models><model file="ok.3d"><texture file="notimage.png"/></model></models></group></world>
