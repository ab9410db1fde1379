/* loadhq — internal: the flight_control reader, called by the aircraft reader. */
#ifndef LOADHQ_FCS_READ_H
#define LOADHQ_FCS_READ_H

#include "loadhq/fcs.h"
#include "io/yaml_reader.h"

/* Read the flight_control mapping `sec` (NULL: none) into f. */
lhq_status lhq_fcs_read(rd *r, struct fy_node *sec, lhq_fcs *f);

#endif
