<world><group><models><model file="ok.3d"><texture file="png_chunk_2gb.png"/></model></models></group></world>
