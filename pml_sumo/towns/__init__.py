"""Towns: networks, lane geometry and test tracks."""
