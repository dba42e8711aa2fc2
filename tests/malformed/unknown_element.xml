<world><group><modles/></group></world>
