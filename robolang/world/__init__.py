"""World modelling: GDP solids (CSG on exact meshes), their boundary representation, mass properties."""
