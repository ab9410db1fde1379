/* loadhq — the optional handling_qualities section of an aircraft package
 * (docs/data-format.md): the MIL-F-8785C class and flight-phase category the
 * aircraft is rated against by default.  Internal to the aircraft reader. */
#ifndef LOADHQ_HQ_CLASS_READER_H
#define LOADHQ_HQ_CLASS_READER_H

#include "loadhq/aircraft.h"
#include "io/yaml_reader.h"

/* root.handling_qualities into ac->hq_class / ac->hq_category ("" when absent). */
lhq_status lhq_hq_class_read(rd *r, struct fy_node *root, lhq_aircraft *ac);

/* A class / category name of MIL-F-8785C (I, II-C, II-L, III, IV; A, B, C):
 * also what report.class / report.category may say (report_config.c). */
int lhq_hq_class_known(const char *s);
int lhq_hq_category_known(const char *s);

#endif
