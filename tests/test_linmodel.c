/* The coupled body-axis model: Tables 2-6..2-8 (riemer1984), the program's
 * own elimination (lines 2610-4260) as an independent method, the SI twin. */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lhq_aircraft *ac; /* the group's A-7D, loaded by a7d_group_setup */

static int setup(void **state)
{
    int rc = a7d_group_setup(state);
    ac = *state;
    return rc;
}

static void model_at(const lhq_aircraft *a, double n, lhq_compat c, lhq_point *p)
{
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, n};
    lhq_error e;
    if (lhq_point_model(a, &s, c, LHQ_FCS_BASIC, p, &e) != LHQ_OK)
        fail_msg("%s", e.msg);
}

/* Every element within half a unit of the printed fifth decimal or 0.2 % of
 * the reconciled value, under the riemer1984 profile.  No element is
 * excused.  The largest relative difference is 1 g A(1,2), 4.61056 against
 * 4.60561 (0.11 %): the thesis entered CL = .2242 for n W/qS = .224235
 * (Table 2-5's L = 25334.10 lb); loadhq computes CL from the trim. */
static void check_tables(int g)
{
    lhq_point *p = malloc(sizeof *p);
    model_at(ac, g, LHQ_COMPAT_RIEMER1984, p);
    char base[64];
    snprintf(base, sizeof base, "/tables_2_6_2_7_2_8/%dg", g);
    struct fy_node *t = ref_at(NULL, base);
    int bad = 0;
    double worst = 0.0;
    char worst_at[32] = "";
    for (int mi = 0; mi < 2; mi++) {
        char m = mi ? 'B' : 'A';
        int cols = mi ? 3 : 8;
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < cols; j++) {
                char q[64];
                snprintf(q, sizeof q, "/%c/%d/%d/value", m, i, j);
                double want = ref_num(t, q);
                double got = mi ? LHQ_B(&p->model, i, j) : LHQ_A(&p->model, i, j);
                double tol = fmax(0.5e-5, 0.002 * fabs(want)) + 1e-12;
                if (fabs(got - want) > 0.5e-5 && fabs(got - want) / fabs(want) > worst) {
                    worst = fabs(got - want) / fabs(want);
                    snprintf(worst_at, sizeof worst_at, "%c(%d,%d)", m, i + 1, j + 1);
                }
                if (fabs(got - want) > tol) {
                    printf("  %d g %c(%d,%d): loadhq %.6g, seed %.6g FAIL\n", g, m, i + 1, j + 1,
                           got, want);
                    bad++;
                }
            }
    }
    free(p);
    printf("  %d g: largest relative difference beyond the fifth decimal %.3f %% at %s\n", g,
           100 * worst, worst_at);
    if (bad)
        fail_msg("%d elements of the %d g matrices outside tolerance", bad, g);
}

static void test_table_2_6(void **state) { (void)state; check_tables(1); }
static void test_table_2_7(void **state) { (void)state; check_tables(2); }
static void test_table_2_8(void **state) { (void)state; check_tables(3); }

/* B(7,3): the seed's .45114/.34555 (1, 2 g) and, at 3 g, .17345 need the
 * program's L_r (line 4150); eq B115 (the default) gives N'_da = (N_da Ix +
 * L_da Ixz)/I1.  The 3 g value is NOT as printed: the OCR text prints .17745
 * (Table 2-8); .17345 is the reconciled reading (tests/reference/
 * seed-tables.json, copied from shared/reference: "'.17745' 3->7
 * (suspected)").  Which reading the seed's other numbers support is tested
 * in test_b73_3g_reading. */
static void test_b73_profiles(void **state)
{
    (void)state;
    lhq_point *p = malloc(sizeof *p), *d = malloc(sizeof *d);
    static const double printed[3] = {0.45114, 0.34555, 0.17345}; /* 3 g: reconciled */
    for (int g = 1; g <= 3; g++) {
        model_at(ac, g, LHQ_COMPAT_RIEMER1984, p);
        model_at(ac, g, LHQ_COMPAT_NONE, d);
        check_close("B(7,3) riemer1984", LHQ_B(&p->model, 6, 2), printed[g - 1],
                    fmax(0.5e-5, 0.002 * printed[g - 1]));
        /* independent: eq B115 from the body-axis derivatives */
        lhq_body_lateral bl;
        lhq_lateral_to_body(&d->trim.coeffs, d->trim.alpha, &bl);
        double q2 = ac->qbar * ac->S * ac->b;
        double I1 = ac->Ix * ac->Iz - ac->Ixz * ac->Ixz;
        double nda = (q2 * bl.Cn_da * ac->Ix + q2 * bl.Cl_da * ac->Ixz) / I1;
        check_close("B(7,3) eq B115", LHQ_B(&d->model, 6, 2), nda, 1e-12 * fabs(nda));
        printf("  %d g B(7,3): eq B115 %.5f, riemer1984 %.5f\n", g, LHQ_B(&d->model, 6, 2),
               LHQ_B(&p->model, 6, 2));
    }
    /* a7d-reading section 4: eq B115 gives about -.329 at 1 g */
    model_at(ac, 1, LHQ_COMPAT_NONE, d);
    check_close("1 g B(7,3) eq B115", LHQ_B(&d->model, 6, 2), -0.329, 0.0015);
    free(p);
    free(d);
}

/* The 3 g B(7,3): printed .17745, reconciled .17345.  What each reading
 * implies downstream:
 *  - line 4150 on the data package: the program's formula, which gives the
 *    1 g value to every printed digit (.45114), gives .17345 at 3 g to half a
 *    unit of the fifth decimal, 400 units of it from .17745;
 *  - Table 3-1, Full Aug, 3 g: B(7,3) enters A through the roll-rate
 *    feedback.  Both readings are put through the same assembly; each root
 *    is compared with the table (1 % or half a printed unit).  The table is
 *    reproduced with .17345; with .17745 the roots move by far less than the
 *    table's precision (the roll-rate gain .1 scales the change to 4e-5 in
 *    A(7,6)), so Table 3-1 cannot tell the two readings apart and the
 *    decision rests on the first point. */
static void test_b73_3g_reading(void **state)
{
    (void)state;
    struct fy_node *b = ref_at(NULL, "/tables_2_6_2_7_2_8/3g/B/6/2");
    const double printed = ref_num(b, "/printed"), reconciled = ref_num(b, "/value");
    assert_true(fabs(printed - 0.17745) < 1e-12 && fabs(reconciled - 0.17345) < 1e-12);
    lhq_point *p = malloc(sizeof *p), *q = malloc(sizeof *q);
    lhq_point_work *ws = malloc(sizeof *ws);
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 3.0};
    lhq_error e;
    int full = lhq_point_config(ac, "full");
    if (lhq_point_model(ac, &s, LHQ_COMPAT_RIEMER1984, full, p, &e))
        fail_msg("%s", e.msg);
    check_close("3 g B(7,3) by line 4150 against the reconciled reading",
                LHQ_B(&p->basic, 6, 2), reconciled, 0.5e-5 + 1e-12);
    assert_true(fabs(LHQ_B(&p->basic, 6, 2) - printed) > 100 * 0.5e-5);
    const double reading[2] = {reconciled, printed};
    unsigned out[2];
    double roll[2], dr[2];
    for (int k = 0; k < 2; k++) {
        memcpy(q, p, sizeof *q);
        LHQ_B(&q->basic, 6, 2) = reading[k];
        lhq_accel_rows acc;
        lhq_accel_rows_at(ac, &q->trim, &acc);
        if (lhq_fcs_assemble(ac, &q->trim, &q->basic, &acc, full, LHQ_COMPAT_RIEMER1984,
                             &ws->fcs, &q->model, &q->surf, &e))
            fail_msg("%s", e.msg);
        lhq_ss_round(&q->model, 5);
        if (lhq_modes_analyze(&q->model, &q->modal, &e))
            fail_msg("%s", e.msg);
        out[k] = ref_table_3_1_outside(&q->modal, "full_augmentation", 3, LHQ_MODE_SPIRAL);
        roll[k] = lhq_modes_find(&q->modal, LHQ_MODE_ROLL)->re;
        dr[k] = lhq_modes_find(&q->modal, LHQ_MODE_DUTCH_ROLL)->re;
    }
    printf("  3 g full aug with B(7,3) = %.5f: roll %.5f, dutch roll re %.5f, roots outside "
           "Table 3-1 %#x\n  3 g full aug with B(7,3) = %.5f: roll %.5f, dutch roll re %.5f, "
           "roots outside Table 3-1 %#x\n", reading[0], roll[0], dr[0], out[0], reading[1],
           roll[1], dr[1], out[1]);
    assert_int_equal(out[0], 0);
    assert_int_equal(out[1], 0); /* Table 3-1 does not decide between the readings */
    free(p);
    free(q);
    free(ws);
}

/* The program's explicit elimination (lines 2610-4260, with the OCR'd names
 * of a7d-reading section 4.5 restored and X_de per eq 2.13), written out
 * here independently of the library's E^-1 F solve. */
static void program_matrices(const lhq_aircraft *a, const lhq_trim *t, double A[8][8],
                             double B[8][3])
{
    const double *c = t->coeffs.c;
    double CA = cos(t->alpha), SA = sin(t->alpha), CB = cos(t->beta), SB = sin(t->beta);
    double CF = cos(t->phi), SF = sin(t->phi), VE = a->V, M = a->mass, W = a->weight;
    double QE = t->q, PE = t->p, RE = t->r, TH = t->theta, CT = cos(TH), ST = sin(TH);
    double Q1 = a->qbar * a->S, Q5 = Q1 * a->cbar, Q6 = Q5 * a->cbar / (2 * VE), Q7 = Q6 / a->cbar;
    double Q8 = Q1 / VE, CL = t->n * W / Q1;
    double DL[17] = {0, Q5 * c[LHQ_CM_ALPHA], Q5 * c[LHQ_CM_DE], Q1 * c[LHQ_CL_ALPHA],
                     Q1 * c[LHQ_CL_DE], Q6 * c[LHQ_CM_Q], Q7 * c[LHQ_CL_Q], Q1 * CL,
                     Q8 * (2 * CL + c[LHQ_CL_V]), Q7 * c[LHQ_CL_ALPHADOT], Q1 * c[LHQ_CD],
                     Q8 * (2 * c[LHQ_CD] + c[LHQ_CD_V]), Q1 * c[LHQ_CD_ALPHA],
                     Q1 * c[LHQ_CD_DE], (Q5 / VE) * c[LHQ_CM_V], 0, Q6 * c[LHQ_CM_ALPHADOT]};
    double X1 = -DL[11] * CA + DL[8] * SA, X2 = DL[10] * SA - DL[12] * CA + DL[7] * CA + DL[3] * SA;
    double X3 = -DL[9] * SA, X4 = DL[6] * SA, X5 = DL[4] * SA - DL[13] * CA; /* eq 2.13 */
    double Z1 = -DL[11] * SA - DL[8] * CA, Z2 = -DL[10] * CA + DL[7] * SA - DL[3] * CA - DL[12] * SA;
    double Z3 = DL[9] * CA, Z4 = -DL[6] * CA, Z5 = -DL[4] * CA - DL[13] * SA;
    lhq_body_lateral b;
    lhq_lateral_to_body(&t->coeffs, t->alpha, &b);
    double q1 = Q1, q2 = Q1 * a->b, q3 = q2 / (2 * VE), q4 = q3 * a->b;
    double DB[16] = {0, q1 * b.CY_beta, q1 * b.CY_dr, q1 * b.CY_da, q3 * b.CY_p, q3 * b.CY_r,
                     q2 * b.Cl_beta, q2 * b.Cl_dr, q2 * b.Cl_da, q4 * b.Cl_p, q4 * b.Cl_r,
                     q2 * b.Cn_beta, q2 * b.Cn_dr, q2 * b.Cn_da, q4 * b.Cn_p, q4 * b.Cn_r};
    /* program numbering: DB(7)=Clp, DB(8)=Clr, DB(9)=Cldr, DB(10)=Clda,
     * DB(12)=Cnp, DB(13)=Cnr, DB(14)=Cndr, DB(15)=Cnda; remap: */
    double Yb = DB[1], Ydr = DB[2], Yda = DB[3], Yp = DB[4], Yr = DB[5];
    double Lb = DB[6], Ldr = DB[7], Lda = DB[8], Lp = DB[9], Lr = DB[10];
    double Nb = DB[11], Ndr = DB[12], Nda = DB[13], Np = DB[14], Nr = DB[15];
    double AX = M * CA * CB, BX = X3 - M * VE * SA * CB, CX = M * VE * CA * SB;
    double DX = X1 - M * QE * SA * CB + M * RE * SB, EX = X2 - M * QE * VE * CA * CB;
    double FX = X4 - M * VE * SA * CB, GX = -W * CT, HX = M * VE * (QE * SA * SB + RE * CB);
    double KX = M * VE * SB, WX = X5;
    double AY = M * SB, CY = M * VE * CB, DY = M * CB * (PE * SA - RE * CA);
    double EY = M * VE * CB * (RE * SA + PE * CA), GY = -W * SF * ST;
    double HY = Yb + M * VE * SB * (RE * CA - PE * SA), JY = Yp + M * VE * SA * CB;
    double KY = Yr - M * VE * CA * CB, QY = W * CF * CT, RY = Ydr, SY = Yda;
    double AZ = M * SA * CB, BZ = Z3 + M * VE * CA * CB, CZ = -M * VE * SA * SB;
    double DZ = Z1 - M * PE * SB + M * QE * CA * CB, EZ = Z2 - M * QE * VE * SA * CB;
    double FZ = Z4 + M * VE * CA * CB, GZ = -W * CF * ST, HZ = -M * VE * (PE * CB + QE * CA * SB);
    double JZ = -M * VE * SB, QZ = -W * SF * CT, WZ = Z5;
    double C1 = CX / CY, A1 = AX - C1 * AY, D1 = DX - C1 * DY, E1 = EX - C1 * EY;
    double G1 = GX - C1 * GY, H1 = HX - C1 * HY, J1 = -C1 * JY, K1 = KX - C1 * KY;
    double Qa = -C1 * QY, R1 = -C1 * RY, S1 = -C1 * SY;
    double C2 = CZ / CY, A2 = AZ - C2 * AY, D2 = DZ - C2 * DY, E2 = EZ - C2 * EY;
    double G2 = GZ - C2 * GY, H2 = HZ - C2 * HY, J2 = JZ - C2 * JY, K2 = -C2 * KY;
    double Qb = QZ - C2 * QY, R2 = -C2 * RY, S2 = -C2 * SY;
    double C3 = BZ / (A1 * BZ - A2 * BX), B1 = BX / BZ;
    double r1[12] = {D1 - B1 * D2, E1 - B1 * E2, FX - B1 * FZ, G1 - B1 * G2, H1 - B1 * H2,
                     J1 - B1 * J2, K1 - B1 * K2, Qa - B1 * Qb, WX - B1 * WZ, R1 - B1 * R2,
                     S1 - B1 * S2};
    double A3 = A2 / A1, C4 = A1 / (BZ * A1 - BX * A2);
    double r2[12] = {D2 - A3 * D1, E2 - A3 * E1, FZ - A3 * FX, G2 - A3 * G1, H2 - A3 * H1,
                     J2 - A3 * J1, K2 - A3 * K1, Qb - A3 * Qa, WZ - A3 * WX, R2 - A3 * R1,
                     S2 - A3 * S1};
    memset(A, 0, sizeof(double) * 64);
    memset(B, 0, sizeof(double) * 24);
    for (int j = 0; j < 8; j++) {
        A[0][j] = C3 * r1[j];
        A[1][j] = C4 * r2[j];
    }
    for (int j = 0; j < 3; j++) {
        B[0][j] = C3 * r1[8 + j];
        B[1][j] = C4 * r2[8 + j];
    }
    double IX = a->Ix, IY = a->Iy, IZ = a->Iz, ZX = a->Ixz, MAD = DL[16];
    double C5 = 1 / IY;
    A[2][0] = C5 * (DL[14] + MAD * A[1][0]);
    A[2][1] = C5 * (DL[1] + MAD * A[1][1]);
    A[2][2] = C5 * (DL[5] + MAD * A[1][2]);
    A[2][3] = C5 * MAD * A[1][3];
    A[2][4] = C5 * MAD * A[1][4];
    A[2][5] = C5 * (RE * (IZ - IX) - 2 * PE * ZX + MAD * A[1][5]);
    A[2][6] = C5 * (PE * (IZ - IX) + 2 * RE * ZX + MAD * A[1][6]);
    A[2][7] = C5 * MAD * A[1][7];
    B[2][0] = C5 * (DL[2] + MAD * B[1][0]);
    B[2][1] = C5 * MAD * B[1][1];
    B[2][2] = C5 * MAD * B[1][2];
    A[3][2] = CF;
    A[3][6] = -SF;
    A[3][7] = -(QE * SF + RE * CF);
    double C6 = 1 / CY, r5[8] = {DY, EY, 0, GY, HY, JY, KY, QY};
    for (int j = 0; j < 8; j++)
        A[4][j] = C6 * (r5[j] - AY * A[0][j]);
    B[4][0] = -C6 * AY * B[0][0];
    B[4][1] = C6 * (RY - AY * B[0][1]);
    B[4][2] = C6 * (SY - AY * B[0][2]);
    double I1 = IX * IZ - ZX * ZX, I2 = (IZ * (IY - IZ) - ZX * ZX) / I1;
    double I3 = (ZX * IZ + ZX * (IX - IY)) / I1, I4 = (IX * (IX - IY) + ZX * ZX) / I1;
    double I5 = (ZX * (IY - IZ) - ZX * IX) / I1;
    A[5][2] = RE * I2 + PE * I3;
    A[5][4] = (Lb * IZ + Nb * ZX) / I1;
    A[5][5] = (Lp * IZ + Np * ZX) / I1 + QE * I3;
    A[5][6] = (Lr * IZ + Nr * ZX) / I1 + QE * I2;
    B[5][1] = (Ldr * IZ + Ndr * ZX) / I1;
    B[5][2] = (Lda * IZ + Nda * ZX) / I1;
    A[6][2] = PE * I4 + RE * I5;
    A[6][4] = (Nb * IX + Lb * ZX) / I1;
    A[6][5] = (Np * IX + Lp * ZX) / I1 + QE * I4;
    A[6][6] = (Nr * IX + Lr * ZX) / I1 + QE * I5;
    B[6][1] = (Ndr * IX + Ldr * ZX) / I1;
    B[6][2] = (Nda * IX + Lda * ZX) / I1; /* eq B115 */
    double TT = tan(TH);
    A[7][2] = SF * TT;
    A[7][3] = (RE * CF + QE * SF) / (CT * CT);
    A[7][5] = 1;
    A[7][6] = CF * TT;
    A[7][7] = (QE * CF - RE * SF) * TT;
}

static void test_against_program_elimination(void **state)
{
    (void)state;
    lhq_point *p = malloc(sizeof *p);
    for (int pro = 0; pro < 2; pro++)
        for (double n = 1.0; n <= 3.0; n += 0.5) {
            /* the program eliminates eqs B78-B86 as printed: riemer1984:partials */
            lhq_compat c = (pro ? LHQ_COMPAT_RIEMER1984 : LHQ_COMPAT_NONE) | LHQ_COMPAT_PARTIALS;
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, n};
            lhq_error e;
            assert_int_equal(lhq_trim_solve(ac, &s, c, &p->trim, &e), LHQ_OK);
            assert_int_equal(lhq_linearize(ac, &p->trim, LHQ_COMPAT_PARTIALS, &p->model, &e),
                             LHQ_OK);
            double A[8][8], B[8][3];
            program_matrices(ac, &p->trim, A, B);
            for (int i = 0; i < 8; i++) {
                for (int j = 0; j < 8; j++) {
                    char w[64];
                    snprintf(w, sizeof w, "n=%g A(%d,%d) vs program lines", n, i + 1, j + 1);
                    check_close(w, LHQ_A(&p->model, i, j), A[i][j], 1e-10 * (1 + fabs(A[i][j])));
                }
                for (int j = 0; j < 3; j++) {
                    char w[64];
                    snprintf(w, sizeof w, "n=%g B(%d,%d) vs program lines", n, i + 1, j + 1);
                    check_close(w, LHQ_B(&p->model, i, j), B[i][j], 1e-10 * (1 + fabs(B[i][j])));
                }
            }
        }
    free(p);
}

/* Wings level the two motions decouple exactly (eqs B78-B88 with the turn
 * terms zero), and the profile changes only B(7,3) and the rounding. */
static void test_one_g_structure(void **state)
{
    (void)state;
    lhq_point *d = malloc(sizeof *d), *r = malloc(sizeof *r);
    model_at(ac, 1.0, LHQ_COMPAT_NONE, d);
    model_at(ac, 1.0, LHQ_COMPAT_RIEMER1984, r);
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++)
            if ((i < 4) != (j < 4))
                check_close("1 g coupling element", LHQ_A(&d->model, i, j), 0.0, 1e-15);
    /* Vdot = -g sin(gamma), gamma = theta - alpha wings level */
    check_close("A(1,4) = -g cos(theta - alpha)", LHQ_A(&d->model, 0, 3),
                -ac->g * cos(d->trim.theta - d->trim.alpha), 1e-12);
    for (int i = 0; i < 64; i++)
        check_close("profiles differ by rounding only (A)", r->model.A[i], d->model.A[i], 0.5e-5 + 1e-12);
    for (int i = 0; i < 24; i++)
        if (i != LHQ_X_R * 3 + LHQ_U_DA)
            check_close("profiles differ by rounding only (B)", r->model.B[i], d->model.B[i],
                        0.5e-5 + 1e-12);
    free(d);
    free(r);
}

static void test_si_twin_same_matrices(void **state)
{
    (void)state;
    lhq_aircraft *en = malloc(sizeof *en), *si = malloc(sizeof *si);
    load_data("twin-english.yaml", en);
    load_data("twin-si.yaml", si);
    lhq_point *a = malloc(sizeof *a), *b = malloc(sizeof *b);
    for (double n = 1.0; n <= 2.0; n += 1.0) {
        model_at(en, n, LHQ_COMPAT_NONE, a);
        model_at(si, n, LHQ_COMPAT_NONE, b);
        for (int i = 0; i < 64; i++)
            check_close("A English vs SI", b->model.A[i], a->model.A[i],
                        1e-8 * (1 + fabs(a->model.A[i])));
        for (int i = 0; i < 24; i++)
            check_close("B English vs SI", b->model.B[i], a->model.B[i],
                        1e-8 * (1 + fabs(a->model.B[i])));
    }
    free(a);
    free(b);
    free(en);
    free(si);
}

/* Table 2-3's body-axis columns: the rotation of program lines 330-470
 * applied to the stability-axis data, to the printed 4 decimals. */
static void test_table_2_3_body(void **state)
{
    (void)state;
    struct fy_document *d = fy_document_build_from_file(NULL, LHQ_TEST_REFDIR "/table_2_3_body.json");
    assert_non_null(d);
    struct fy_node *root = fy_document_root(d);
    for (int g = 1; g <= 3; g++) {
        char p[64];
        snprintf(p, sizeof p, "/alpha_deg/%dg", g);
        double alpha = ref_num(root, p) * LHQ_DEG;
        lhq_coeffs c;
        lhq_error e;
        assert_int_equal(lhq_aircraft_coeffs(ac, alpha, &c, &e), LHQ_OK);
        lhq_body_lateral b;
        lhq_lateral_to_body(&c, alpha, &b);
        const struct { const char *k; double v; } got[] = {
            {"CY_p", b.CY_p},     {"CY_r", b.CY_r},   {"Cl_beta", b.Cl_beta}, {"Cl_p", b.Cl_p},
            {"Cl_r", b.Cl_r},     {"Cl_dr", b.Cl_dr}, {"Cl_da", b.Cl_da},     {"Cn_beta", b.Cn_beta},
            {"Cn_p", b.Cn_p},     {"Cn_r", b.Cn_r},   {"Cn_dr", b.Cn_dr},     {"Cn_da", b.Cn_da}};
        snprintf(p, sizeof p, "/%dg", g);
        int rows = ref_count(root, p);
        assert_int_equal(rows, 12);
        for (int i = 0; i < rows; i++) {
            char q[64], w[80];
            snprintf(q, sizeof q, "/%dg/%d/key", g, i);
            assert_string_equal(fy_node_get_scalar0(ref_at(root, q)), got[i].k);
            snprintf(q, sizeof q, "/%dg/%d/value", g, i);
            snprintf(w, sizeof w, "Table 2-3 %d g body %s", g, got[i].k);
            /* printed to 4 decimals or 3 significant digits (E format) */
            double want = ref_num(root, q);
            double tol = fmax(0.5e-4, 0.5e-2 * fabs(want)) + 1e-9;
            check_close(w, got[i].v, want, tol);
        }
    }
    fy_document_destroy(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_2_6),       cmocka_unit_test(test_table_2_7),
        cmocka_unit_test(test_table_2_8),       cmocka_unit_test(test_b73_profiles),
        cmocka_unit_test(test_b73_3g_reading),
        cmocka_unit_test(test_against_program_elimination),
        cmocka_unit_test(test_one_g_structure), cmocka_unit_test(test_si_twin_same_matrices),
        cmocka_unit_test(test_table_2_3_body),
    };
    return cmocka_run_group_tests(tests, setup, a7d_group_teardown);
}
