/* loadhq — internal: the reader of the optional `presets:` section and of
 * flight_control.simulate_as, called by the aircraft reader after the
 * flight_control section. */
#ifndef LOADHQ_PRESETS_READER_H
#define LOADHQ_PRESETS_READER_H

#include "loadhq/aircraft.h"
#include "io/yaml_reader.h"

lhq_status lhq_presets_read(rd *r, struct fy_node *root, lhq_aircraft *ac);

#endif
