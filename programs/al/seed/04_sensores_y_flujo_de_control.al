{ Seed course, "Uso de sensores y flujo de control": the AL part, as written on the slide
  (the ';' before DO and before each WITH line continues the statement, warning W101). The
  REQUIRE line and the first MOVE (to where the slide starts, the bolt head) are ours. }
REQUIRE "punto_A.al";
MOVE barm TO cabeza_tornillo;

{Test para detectar la presencia de agujeros con un sensor de fuerza}
MOVE barm TO ⊗ - 1*Z*pulgadas ON FORCE(Z) > 10*onzas;
DO ABORT("No hay agujero");
{Insertar tornillo}
MOVE barm TO taladro_bloque;
WITH FORCE(Z) = -10*onzas WITH FORCE(X) = 0*onzas WITH
FORCE(Y) = 0*onzas WITH DURATION = 3*segundos;
