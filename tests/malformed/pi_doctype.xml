<?xml version="1.0"?>
<?style a>b?>
<!DOCTYPE world [<!ENTITY a "b">]>
<world/>
