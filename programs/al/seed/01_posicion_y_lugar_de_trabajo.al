{ Seed course, "Especificación de posición y lugar de trabajo": positions and reference
  frames of the work cell, then the features of the objects. As written on the slide. }

base ← FRAME(nilrot, VECTOR(20,0,15)*pulgadas);
bloque ← FRAME(ROT(Z,90*grad), VECTOR(20,15,0)*pulgadas);
alimentador ← FRAME(nilrot, VECTOR(25,20,0)*pulgadas);

T6 ← base * TRANS(ROT(X,180*grad), VECTOR(15,0,0)*pulgadas);
E ← T6 * TRANS(nilrot, VECTOR(0,0,5)*pulgadas);
punta_tornillo ← alimentador * TRANS(nilrot, nilvect);
cabeza_tornillo ← punta_tornillo * TRANS(nilrot, VECTOR(0,0,1)*pulgadas);
taladro_bloque ← bloque * TRANS(nilrot, VECTOR(0,2,3)*pulgadas);
