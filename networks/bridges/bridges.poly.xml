<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="river" type="water" color="0.2,0.45,0.8" fill="1" layer="-1" shape="-80.00,138.00 120.00,141.00 300.00,137.00 480.00,140.00 480.00,162.00 300.00,160.00 120.00,163.00 -80.00,161.00"/>
</additional>
