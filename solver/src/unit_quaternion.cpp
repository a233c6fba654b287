// The maps of unit_quaternion.hpp are inline there (per RFE and output sample, a few products
// each); this file keeps the header compiled on its own.
#include "unit_quaternion.hpp"
