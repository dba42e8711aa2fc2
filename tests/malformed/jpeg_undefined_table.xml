<world><group><models><model file="ok.3d"><texture file="jpeg_undefined_table.jpg"/></model></models></group></world>
