<world><window width="16384" height="16384"/><group><models><model file="ok.3d"/></models></group></world>
