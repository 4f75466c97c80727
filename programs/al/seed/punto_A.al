{ The motion slides move the arm to a point A that the seed never defines. This file adds
  it: three inches above the bolt head, with the hand pointing down (z of the hand along -z of
  the table), as a grasp from above needs. Not part of the seed. }

REQUIRE "01_posicion_y_lugar_de_trabajo.al";
A ← FRAME(ROT(X,180*grad), POS(cabeza_tornillo) + VECTOR(0,0,3)*pulgadas);
