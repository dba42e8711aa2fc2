<scene><group><rotate angle="1" axisY="1"/><rotate angle="2" axisY="1"/></group></scene>
