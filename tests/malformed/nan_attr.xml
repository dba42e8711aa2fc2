<world><group><transform><translate x="NaN"/></transform></group></world>
