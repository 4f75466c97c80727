BEGIN "hand over"
  { Two arms in parallel (COBEGIN … COEND) synchronised by events: the blue arm brings a
    part to a meeting frame, the yellow arm takes it over. }
  EVENT ready, released;
  FRAME meet, part_b;
  { the blue hand reaches out towards the yellow arm (its z along +y) }
  meet   ← FRAME(ROT(xhat, -90*deg), VECTOR(28, 18, 8)*inches);
  part_b ← FRAME(ROT(xhat, 180*deg), VECTOR(15, 20, 0.5)*inches);

  COBEGIN
    BEGIN "blue"
      OPEN bhand TO 2*inches;
      MOVE barm TO part_b WITH APPROACH = 3*zhat*inches;
      CLOSE bhand TO 0.5*inches;
      MOVE barm TO meet;
      SIGNAL ready;
      WAIT released;               { yellow has closed on the part }
      OPEN bhand TO 2*inches;
      MOVE barm TO bpark;
    END "blue";
    BEGIN "yellow"
      OPEN yhand TO 2*inches;
      WAIT ready;
      { facing the blue hand: 2 in beyond its fingertips, the yellow hand's z pointing back }
      MOVE yarm TO meet * TRANS(ROT(xhat, 180*deg), 2*zhat*inches)
           WITH APPROACH = 3*yhat*inches;
      CLOSE yhand TO 0.5*inches;
      SIGNAL released;
      MOVE yarm TO ypark;
    END "yellow";
  COEND;
END "hand over";
