"""GDP, the solid modeller: solids (CSG on exact meshes), their boundary representation, mass properties."""
