/* loadhq — umbrella header for libloadhq. */
#ifndef LOADHQ_H
#define LOADHQ_H

#include "loadhq/limits.h"
#include "loadhq/error.h"
#include "loadhq/text.h"
#include "loadhq/units.h"
#include "loadhq/fcs.h"
#include "loadhq/table.h"
#include "loadhq/compat.h"
#include "loadhq/aircraft.h"
#include "loadhq/trim.h"
#include "loadhq/linmodel.h"
#include "loadhq/modes.h"
#include "loadhq/eigvec.h"
#include "loadhq/augment.h"
#include "loadhq/pipeline.h"
#include "loadhq/tf.h"
#include "loadhq/plot.h"
#include "loadhq/hqparams.h"
#include "loadhq/expm.h"
#include "loadhq/sim.h"
#include "loadhq/milspec.h"
#include "loadhq/flighttest.h"
#include "loadhq/figurelist.h"
#include "loadhq/aero.h"
#include "loadhq/nlmodel.h"
#include "loadhq/nlfcs.h"
#include "loadhq/nlsim.h"

#define LOADHQ_VERSION "0.1.0"

#endif
