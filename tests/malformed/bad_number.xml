<world><group><transform><scale x="1" y="two" z="1"/></transform></group></world>
