<world><group><models><model file="ok.3d"><texture file="jpeg_dht.jpg"/></model></models></group></world>
