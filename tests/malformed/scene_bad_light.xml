<scene><lights><light type="LASER"/></lights></scene>
