<world><group></world>
