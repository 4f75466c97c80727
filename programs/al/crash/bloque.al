BEGIN "bloque"
  { A crash for the simulator's robustness table (tests/benchmarks/robustness.py): the closed
    fingers driven 2 in into the solid part of the block `bloque` (its top is 3 in above the
    table; the point is 1.2 in beside its hole), 3 in in 1 s, unguarded. A trustworthy
    simulation stops it with exit 3. Run it: robolang run programs/al/crash/bloque.al --cell tornillo }
  FRAME encima, dentro;
  encima ← FRAME(ROT(X, 180*grad), VECTOR(19.2, 15, 4)*pulgadas);
  dentro ← FRAME(ROT(X, 180*grad), VECTOR(19.2, 15, 1)*pulgadas);
  CLOSE bhand TO 0*pulgadas;
  MOVE barm TO encima WITH DURATION = 3*segundos;
  MOVE barm TO dentro WITH STRAIGHT WITH DURATION = 1*segundos;
  PRINT("los dedos dentro del bloque: ", POS(barm));
  MOVE barm TO encima WITH DURATION = 2*segundos;
END "bloque"
