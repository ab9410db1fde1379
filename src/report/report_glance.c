/* loadhq report — "handling qualities at a glance" (issue 14 item 2): the
 * summary at the top of the page.  STUB (issue 14, H1b): writes nothing. */
#include "report/report_page.h"

lhq_status lhq_rep_sec_glance(lhq_report_page *pg, lhq_error *err)
{
    (void)pg;
    (void)err;
    return LHQ_OK;
}
