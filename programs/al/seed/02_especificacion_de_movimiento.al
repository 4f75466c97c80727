{ Seed course, "Especificación de movimiento": the AL part, as written on the slide. The
  REQUIRE line is ours: it brings in the frames of slide 1 and the point A. }
REQUIRE "punto_A.al";

{Mover el brazo desde reposo a A y luego hacia cabeza_tornillo}
MOVE barm TO A;
MOVE barm TO cabeza_tornillo;
{otra forma de especificar movimiento}
MOVE barm TO cabeza_tornillo VIA A;
{desplazarse a lo largo del eje Z una pulgada (mov. Relativo)}
MOVE barm TO ⊗ - 1 * Z * pulgadas;
