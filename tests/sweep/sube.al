BEGIN "sube"
  { A small program for the sweep tests: the arm goes to a height the sweep sets (alto), says
    it, and refuses to stay above 10 inches. }
  DISTANCE SCALAR alto;
  FRAME destino;
  alto ← 5*inches;
  destino ← FRAME(ROT(xhat, 180*deg), VECTOR(20, 10, 0)*inches + alto*zhat);
  MOVE barm TO destino WITH DURATION = 1*seconds;
  PRINT("alto ", alto);
  IF alto > 10*inches THEN ABORT("demasiado alto");
END "sube"
