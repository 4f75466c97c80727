{ Seed course, "Sentencias de movimiento": the AL part. The slide puts a ';' at the end of
  every line, also before the WITH clauses that continue the MOVE; robolang accepts that layout
  with a warning (W101). The slide writes the opening as "2,5 * pulgadas" with a decimal comma,
  which AL does not accept (error E102, see docs/pages/al-language.md); here it is 2.5. The
  REQUIRE line and the first MOVE (to where the slide starts, the bolt head) are ours. }
REQUIRE "punto_A.al";
MOVE barm TO cabeza_tornillo;

{Mover el brazo desde cabeza_tornillo hasta A}
MOVE barm TO A;
WITH DEPARTURE = Z WRT alimentador;
WITH DURATION = 5 * segundos;
{Abrir la mano 2,5 pulgadas}
OPEN bhand TO 2.5 * pulgadas;
