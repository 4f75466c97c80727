BEGIN "insertar tornillo"
  { The seed's bolt insertion as one program: its work cell (slide "Especificación de posición"),
    its motions and its force test, with what the slides leave out added — the grasp, the
    affixment of the bolt to the hand, retries, and the way back. Units as in the seed. }
  FRAME base, bloque, alimentador, T6, E;
  FRAME punta_tornillo, cabeza_tornillo, taladro_bloque, agarre, sobre_taladro;
  DISTANCE SCALAR diametro, largo;
  SCALAR intentos, agarrado;

  { --- work cell (seed) --- }
  base ← FRAME(nilrot, VECTOR(20,0,15)*pulgadas);
  bloque ← FRAME(ROT(Z,90*grad), VECTOR(20,15,0)*pulgadas);
  alimentador ← FRAME(nilrot, VECTOR(25,20,0)*pulgadas);
  T6 ← base * TRANS(ROT(X,180*grad), VECTOR(15,0,0)*pulgadas);
  E ← T6 * TRANS(nilrot, VECTOR(0,0,5)*pulgadas);
  punta_tornillo ← alimentador * TRANS(nilrot, nilvect);
  cabeza_tornillo ← punta_tornillo * TRANS(nilrot, VECTOR(0,0,1)*pulgadas);
  taladro_bloque ← bloque * TRANS(nilrot, VECTOR(0,2,3)*pulgadas);

  { --- added: the bolt and the grasp --- }
  diametro ← 0.5*pulgadas;
  largo ← 1*pulgadas;
  { the hand points down (z of the hand = -z of the table) and holds the bolt by its head }
  agarre ← FRAME(ROT(X,180*grad), POS(cabeza_tornillo));
  { the bolt stands upright (its tip frame as in the feeder) three inches over the hole }
  sobre_taladro ← taladro_bloque + 3*Z*pulgadas;
  intentos ← 0;
  agarrado ← FALSE;

  OPEN bhand TO diametro + 1*pulgadas;
  MOVE barm TO agarre
       WITH APPROACH = 3*Z*pulgadas
       WITH DURATION = 3*segundos;
  DO
    BEGIN
      CLOSE bhand TO 0.9*diametro;
      IF bhand < 0.5*diametro THEN
        BEGIN { the fingers closed on nothing: open, go a little lower, try again }
          OPEN bhand TO diametro + 1*pulgadas;
          MOVE barm TO ⊗ - 0.25*Z*pulgadas;
        END
      ELSE agarrado ← TRUE;
      intentos ← intentos + 1;
    END
  UNTIL agarrado OR intentos ≥ 3;
  IF NOT agarrado THEN ABORT("no se pudo agarrar el tornillo");

  { from now on the bolt tip moves with the hand }
  AFFIX punta_tornillo TO barm RIGIDLY;

  { --- transfer, leaving the feeder along its z axis (seed) --- }
  MOVE punta_tornillo TO taladro_bloque
       VIA sobre_taladro
       WITH DEPARTURE = Z WRT alimentador
       WITH APPROACH = 2*Z*pulgadas
       WITH DURATION = 5*segundos;

  { --- the seed's force test: if the bolt meets resistance at once there is no hole --- }
  MOVE barm TO ⊗ - 1*Z*pulgadas
       ON FORCE(Z) > 10*onzas DO ABORT("No hay agujero");

  { --- insert under force control, complying sideways (seed) --- }
  MOVE punta_tornillo TO taladro_bloque - largo*Z
       WITH FORCE_FRAME = station IN WORLD
       WITH FORCE(Z) = -10*onzas WITH FORCE(X) = 0*onzas
       WITH FORCE(Y) = 0*onzas WITH DURATION = 3*segundos;

  OPEN bhand TO diametro + 1*pulgadas;
  UNFIX punta_tornillo FROM barm;
  MOVE barm TO ⊗ + 3*Z*pulgadas;
  MOVE barm TO bpark;
END "insertar tornillo";
