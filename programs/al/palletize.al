BEGIN "palletize"
  { Procedures with VALUE parameters, nested FOR loops with dimensioned steps, PRINT. }
  FRAME pallet, feeder;
  SCALAR row, col;
  DISTANCE SCALAR pitch;

  PROCEDURE pick_and_place (FRAME src, dst);
  BEGIN
    OPEN bhand TO 1.5*inches;
    MOVE barm TO src WITH APPROACH = 2*zhat*inches;
    CLOSE bhand TO 0.5*inches;
    MOVE barm TO dst WITH DEPARTURE = 2*zhat*inches
                     WITH APPROACH  = 2*zhat*inches;
    OPEN bhand TO 1.5*inches;
    MOVE barm TO ⊗ + 2*zhat*inches;
  END;

  pitch  ← 2*inches;
  feeder ← FRAME(ROT(xhat, 180*deg), VECTOR(10, 10, 1)*inches);
  pallet ← FRAME(ROT(xhat, 180*deg), VECTOR(30, 10, 1)*inches);
  FOR row ← 0 STEP 1 UNTIL 2 DO
    FOR col ← 0 STEP 1 UNTIL 3 DO
      BEGIN
        pick_and_place(feeder, pallet + VECTOR(row*pitch, col*pitch, 0*inches));
        PRINT("placed part ", row*4 + col + 1);
      END;
  MOVE barm TO bpark;
END "palletize";
