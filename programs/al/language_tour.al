BEGIN "language tour"
  COMMENT A little of everything the checker knows: dimensions, arrays, CASE, typed
  procedures with REFERENCE parameters, frame algebra and the PUMA extensions;
  DIMENSION jerk = distance/time^3;
  ACCELERATION SCALAR g;
  jerk SCALAR j;
  DISTANCE SCALAR delta;
  VELOCITY SCALAR v;
  ANGLE SCALAR theta;
  TIME SCALAR t;
  FORCE SCALAR limit;
  DISTANCE VECTOR offset;
  FRAME ARRAY stations[1:3];
  SCALAR i, mode;
  ROT r;
  TRANS rel;

  SCALAR PROCEDURE hypot (DISTANCE SCALAR a, b);
  BEGIN
    RETURN(SQRT(a*a + b*b)/inches);
  END;

  PROCEDURE twice (REFERENCE DISTANCE SCALAR d);
    d ← 2*d;

  g ← 9.80665*m/s^2;
  t ← 0.5*seconds;
  v ← g*t;
  theta ← ATAN2(3*inches, 4*inches);
  limit ← 1.5*lbs + 4*ounces;
  offset ← VECTOR(1, 2, 0)*inches;
  j ← g/t;
  delta ← 1*inches;
  twice(delta);
  offset ← offset + delta*xhat;
  r ← ROT(zhat, 30*deg) * ROT(xhat, 180*deg);
  FOR i ← 1 STEP 1 UNTIL 3 DO
    stations[i] ← FRAME(r, VECTOR(20 + 2*i, 18, 1)*inches);
  rel ← stations[1] → stations[2];
  PRINT("distance between stations: ", |POS(rel)|, " angle: ", ANGLE(ORIENT(rel)),
        " hypot: ", hypot(3*inches, 4*inches));
  PRINT("z axis of station 1 in the world: ", zhat WRT stations[1]);
  mode ← 1;
  CASE mode OF
    BEGIN
      PRINT("mode 0: nothing");
      MOVE barm TO stations[1] WITH CONFIG = LEFTY, ABOVE, NOFLIP;
      [5] MOVE barm TO stations[2] WITH STRAIGHT WITH SPEED_FACTOR = 0.5;
    END;
  WHILE i > 0 DO i ← i - 1;
  IF |theta - 36.87*deg| < 0.01*deg AND limit > 1*lbs THEN PRINT("ok") ELSE ABORT("arithmetic is broken");
  guard: ON FORCE(zhat) > limit DO BEGIN STOP barm; PRINT("contact at ", FORCE(zhat)) END;
  MOVE barm TO ⊗ - 1*zhat*inches WITH DURATION ≤ 2*seconds;
  DISABLE guard;
  PAUSE 0.5*seconds;
  MOVE barm TO bpark;
END "language tour";
