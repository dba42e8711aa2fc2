<world><group><models><model file="nul_token.3d"/></models></group></world>
