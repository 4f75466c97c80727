BEGIN "tornillo"
  { The seed's bolt example completed into a program for the `tornillo` cell: the slide's work
    cell frames, a grasp of the bolt by its head, the transfer leaving the feeder along its z
    axis, the seed's force test ("if the bolt meets resistance at once, there is no hole") and
    the insertion under force control, pushing down with 10 ounces while complying sideways.
    Run it: robolang run programs/al/tornillo.al --backend bullet --cell tornillo
    (add --without bloque.hole to see the force test fail). Units as in the seed. }
  FRAME base, bloque, alimentador, punta_tornillo, cabeza_tornillo, taladro_bloque;
  FRAME agarre;

  { --- work cell (seed) --- }
  base ← FRAME(nilrot, VECTOR(20,0,15)*pulgadas);
  bloque ← FRAME(ROT(Z,90*grad), VECTOR(20,15,0)*pulgadas);
  alimentador ← FRAME(nilrot, VECTOR(25,20,0)*pulgadas);
  punta_tornillo ← alimentador * TRANS(nilrot, nilvect);
  cabeza_tornillo ← punta_tornillo * TRANS(nilrot, VECTOR(0,0,1)*pulgadas);
  taladro_bloque ← bloque * TRANS(nilrot, VECTOR(0,2,3)*pulgadas);

  { --- grasp: the hand points down, its fingertips just above the bottom of the head --- }
  agarre ← FRAME(ROT(X,180*grad), POS(cabeza_tornillo) + 0.1*Z*pulgadas);
  OPEN bhand TO 1.5*pulgadas;
  MOVE barm TO agarre WITH APPROACH = 3*Z*pulgadas WITH DURATION = 3*segundos;
  CLOSE bhand TO 0.25*pulgadas;
  IF bhand < 0.5*pulgadas THEN ABORT("no se pudo agarrar el tornillo");
  PRINT("agarrado: la pinza mide ", bhand);
  AFFIX punta_tornillo TO barm RIGIDLY;

  { --- transfer: leave the feeder along its z axis, arrive half an inch over the hole --- }
  MOVE punta_tornillo TO taladro_bloque + 0.5*Z*pulgadas
       VIA taladro_bloque + 3*Z*pulgadas
       WITH DEPARTURE = Z WRT alimentador
       WITH APPROACH = 2*Z*pulgadas
       WITH DURATION = 5*segundos;

  { --- the seed's force test --- }
  MOVE barm TO ⊗ - 1*Z*pulgadas WITH DURATION = 6*segundos
       ON FORCE(Z) > 10*onzas DO ABORT("No hay agujero");

  { --- insert under force control, complying sideways (seed) --- }
  MOVE punta_tornillo TO taladro_bloque - 1*Z*pulgadas
       WITH FORCE_FRAME = station IN WORLD
       WITH FORCE(Z) = -10*onzas WITH FORCE(X) = 0*onzas
       WITH FORCE(Y) = 0*onzas WITH DURATION = 3*segundos;
  PRINT("empujando con ", FORCE(Z));

  OPEN bhand TO 1.5*pulgadas;
  UNFIX punta_tornillo FROM barm;
  MOVE barm TO ⊗ + 3*Z*pulgadas;
  MOVE barm TO bpark;
END "tornillo"
