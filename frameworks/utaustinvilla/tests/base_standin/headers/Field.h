// Stand-in for the base code's headers/Field.h: the field's half sizes (metres).
#pragma once

const double HALF_FIELD_X = 15.0;
const double HALF_FIELD_Y = 10.0;
