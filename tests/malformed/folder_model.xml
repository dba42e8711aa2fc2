<world><group><models><model file="folder_model.3d"/></models></group></world>
