<world><group><models><model file="ok.3d"><texture file="bomb.png"/></model></models></group></world>
