BEGIN "barrido"
  { A crash for the simulator's robustness table (tests/benchmarks/robustness.py): the closed
    hand swept sideways through the block `bloque` (3 in high, x 16 to 20 in, y 13.5 to 16.5 in)
    with its fingertips 1.5 in above the table, unguarded, at 42 in/s (1.07 m/s) as it
    passes (19, 15) in — the fastest the PUMA's joints 1 and 3 allow across this block.
    A trustworthy simulation stops it with exit 3.
    Run it: robolang run programs/al/crash/barrido.al --cell tornillo }
  FRAME arriba, antes, centro, despues;
  arriba ← FRAME(ROT(X, 180*grad), VECTOR(22.2, 17.4, 6)*pulgadas);
  antes ← FRAME(ROT(X, 180*grad), VECTOR(22.2, 17.4, 1.5)*pulgadas);
  centro ← FRAME(ROT(X, 180*grad), VECTOR(19, 15, 1.5)*pulgadas);
  despues ← FRAME(ROT(X, 180*grad), VECTOR(16.6, 13.2, 1.5)*pulgadas);
  CLOSE bhand TO 0*pulgadas;
  MOVE barm TO arriba WITH DURATION = 3*segundos;
  MOVE barm TO antes WITH DURATION = 2*segundos;
  MOVE barm TO despues VIA centro WHERE VELOCITY = -42*VECTOR(0.8, 0.6, 0)*pulgadas/segundo;
  PRINT("la mano al otro lado del bloque: ", POS(barm));
END "barrido"
