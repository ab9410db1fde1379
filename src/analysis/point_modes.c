/* loadhq — counts over the points of a table (include/loadhq/pipeline.h). */
#include "loadhq/pipeline.h"

int lhq_points_max_kind(const lhq_point *pts, int nn, int nf, int k, lhq_mode_kind kind)
{
    int most = 0;
    for (int i = 0; i < nn; i++) {
        int cnt = 0;
        const lhq_modal *md = &pts[i * nf + k].modal;
        for (int j = 0; j < md->nmodes; j++)
            cnt += md->modes[j].kind == kind;
        if (cnt > most)
            most = cnt;
    }
    return most;
}
