<world></world>
