<scene><lights><light type="spot" posX="0" posY="2" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="30" exponent="200"/></lights></scene>
