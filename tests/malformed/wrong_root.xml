<scenery><group/></scenery>
