BEGIN "transfer"
  { Via points with WHERE clauses, a global speed factor, and a labelled monitor that is
    created disabled (DEFER) and switched on only for the final descent. }
  FRAME pick, place, over_pick, over_place;
  pick  ← FRAME(ROT(xhat, 180*deg), VECTOR(15, 15, 1)*inches);
  place ← FRAME(ROT(xhat, 180*deg) * ROT(zhat, 90*deg), VECTOR(30, 20, 1)*inches);
  over_pick  ← pick  + 4*zhat*inches;
  over_place ← place + 4*zhat*inches;

  SPEED_FACTOR ← 2;               { everything takes twice as long while debugging }

  OPEN bhand TO 2*inches;
  MOVE barm TO pick WITH APPROACH = 4*zhat*inches;
  CLOSE bhand TO 1*inches;

  bump: DEFER ON FORCE(zhat) > 2*lbs DO STOP barm;
  MOVE barm TO place
       VIA over_pick  WHERE DURATION = 1*seconds,
           over_place WHERE VELOCITY = -2*zhat*inches/seconds
       WITH DEPARTURE = 4*zhat*inches
       WITH APPROACH  = 4*zhat*inches;
  ENABLE bump;                    { guard the final descent only }
  MOVE barm TO ⊗ - 0.25*zhat*inches;
  DISABLE bump;
  OPEN bhand TO 2*inches;
  MOVE barm TO bpark;
END "transfer";
