<world><group><models><model file="ok.3d"><texture file="big_claim.png"/></model></models></group></world>
