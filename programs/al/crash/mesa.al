BEGIN "mesa"
  { A crash for the simulator's robustness table (tests/benchmarks/robustness.py): the closed
    fingertips driven 1 in into the table by an unguarded MOVE from 20 in above it, passing
    the table top at 35 in/s (0.89 m/s; the PUMA's joint 2 allows no more here). A trustworthy
    simulation stops it with exit 3 instead of letting the hand through the table.
    Run it: robolang run programs/al/crash/mesa.al --cell tornillo }
  FRAME encima, superficie, debajo;
  encima ← FRAME(ROT(X, 180*grad), VECTOR(20, 28, 20)*pulgadas);
  superficie ← FRAME(ROT(X, 180*grad), VECTOR(20, 28, 0)*pulgadas);
  debajo ← FRAME(ROT(X, 180*grad), VECTOR(20, 28, -1)*pulgadas);
  CLOSE bhand TO 0*pulgadas;
  MOVE barm TO encima WITH DURATION = 3*segundos;
  MOVE barm TO debajo VIA superficie WHERE VELOCITY = -35*Z*pulgadas/segundo;
  PRINT("los dedos bajo la mesa: ", POS(barm));
  MOVE barm TO encima WITH DURATION = 2*segundos;
END "mesa"
