{ FOO.AL[AL,HE], 1978: the smallest real AL program on the SAIL disk (see the AL notes). }
BEGIN
SCALAR S;
S←TAN(30*DEG);
END;
