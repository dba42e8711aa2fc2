<world><group><transform><translate x="1"/><translate x="2"/></transform></group></world>
