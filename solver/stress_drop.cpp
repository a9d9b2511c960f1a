// Placeholder: implemented by the stress-drop work (issue 2).
#include "solver/stress_drop.hpp"
