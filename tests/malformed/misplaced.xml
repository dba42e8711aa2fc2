<world><transform><translate x="1"/></transform></world>
