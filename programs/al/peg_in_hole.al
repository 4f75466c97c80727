BEGIN "peg in hole"
  { A peg-in-hole insertion in the style of Lozano-Pérez's survey: grasp with retries,
    a fixed feature affixed to the hole, a guarded descent and a compliant insertion. }
  FRAME peg_bottom, peg_grasp, hole_bottom, hole_top;
  DISTANCE SCALAR peg_diameter;
  SCALAR i, tries, grasped;

  peg_diameter ← 0.5*inches;
  peg_bottom  ← FRAME(ROT(xhat, 180*deg), VECTOR(20, 30, 0)*inches);
  hole_bottom ← FRAME(ROT(xhat, 180*deg), VECTOR(25, 35, 0)*inches);
  { where the hand holds the peg, relative to the peg's bottom }
  peg_grasp ← TRANS(nilrot, -3*zhat*inches);
  tries ← 2;  i ← 0;  grasped ← FALSE;

  { the top of the hole is a fixed feature 3 inches above its bottom }
  hole_top ← hole_bottom;
  AFFIX hole_top TO hole_bottom AT TRANS(nilrot, -3*zhat*inches) RIGIDLY;

  OPEN bhand TO peg_diameter + 1*inches;
  MOVE barm TO peg_bottom * peg_grasp;
  WHILE NOT grasped AND i < tries DO
    BEGIN "attempt grasp"
      CLOSE bhand TO 0*inches;
      IF bhand < peg_diameter/2 THEN
        BEGIN
          OPEN bhand TO peg_diameter + 1*inches;
          MOVE barm TO ⊗ - 1*zhat*inches;
        END
      ELSE grasped ← TRUE;
      i ← i + 1;
    END "attempt grasp";
  IF NOT grasped THEN ABORT("failed to grasp the peg");

  AFFIX peg_bottom TO barm RIGIDLY;
  MOVE peg_bottom TO hole_top;
  MOVE barm TO ⊗ - 1*zhat*inches
       ON FORCE(zhat) > 10*ounces DO ABORT("no hole");
  MOVE peg_bottom TO hole_bottom DIRECTLY
       WITH FORCE_FRAME = station IN WORLD
       WITH FORCE(zhat) = -10*ounces
       WITH FORCE(xhat) = 0*ounces
       WITH FORCE(yhat) = 0*ounces
       WITH DURATION = 3*seconds;
  UNFIX peg_bottom FROM barm;
  OPEN bhand TO peg_diameter + 1*inches;
END "peg in hole";
