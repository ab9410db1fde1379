/* loadhq — the optional report: section of an aircraft data package (what
 * `loadhq report` shows; docs/data-format.md).  Internal. */
#ifndef LOADHQ_REPORT_CONFIG_H
#define LOADHQ_REPORT_CONFIG_H

#include <libfyaml.h>
#include "io/yaml_reader.h"
#include "loadhq/aircraft.h"

/* Read root's report: section into ac->report (the defaults when absent).
 * Needs ac->fcs read: every configuration named must be defined. */
lhq_status lhq_report_config_read(rd *r, struct fy_node *root, lhq_aircraft *ac);

#endif
