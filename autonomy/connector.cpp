#include "autonomy/connector.hpp"

// The Connector is an interface; this unit gives msh_autonomy a home for its vtable and keeps
// the header self-contained (it is compiled here once).
