"""Physical properties of scene things: the catalogue of shapes, sizes, colours and materials."""
