<scene><group><rotate angle="1" axisY="1"/><rotate angle="2" axisY="1"/><models><model file="ok.3d"/></models></group></scene>
