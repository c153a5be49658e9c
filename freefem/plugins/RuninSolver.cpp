// runin: the solver's sparse kernels. Symmetric factorisations by sequential MUMPS that keep
// their analysis, the plastic part of the consistent tangent added to the elastic stiffness
// at the yielding quadrature points only, and the J2 radial return at every quadrature point.
//
// FreeFEM's `set(A, solver = sparsesolver)` redoes MUMPS' analysis (the fill-reducing
// ordering and the symbolic factorisation) at every factorisation, and converts the matrix
// each time. In a Newton loop the tangent changes its values, never its pattern (the finite
// element couplings, with the contact penalties on the diagonal), so the analysis of the
// first factorisation serves all later ones. This plugin keeps, per numbered slot, one MUMPS
// instance with its analysis and its copy of the pattern; a factorisation whose pattern
// matches the slot's redoes only the numerical phase.
//
// A varf assembly of the tangent evaluates its integrand at every quadrature point of the
// body, though only the points that yield differ from the elastic stiffness; those are a few
// per cent of a rolling track's. plasticTangent adds B' dD B at those points to a copy of the
// stiffness, B the strain matrices that the return map already uses.
//
//   long mumpsFactorise(long slot, matrix A, real[int] d)
//       A symmetric, in half storage (assembled with sym = 1): factorises A + diag(d) in `slot`
//       (LDL^T, MUMPS SYM = 1; d the contact penalties, so that A need not be copied);
//       returns 1 if the analysis was redone (new pattern), 0 if it was reused.
//   long mumpsFactorisePairs(long slot, matrix A, real[int] d, real[int] pairs)
//       as mumpsFactorise, with values added at entries of A's pattern besides the diagonal:
//       pairs = [r0, c0, v0, r1, c1, v1, ...] (0-based; in half storage an entry off the
//       diagonal is given once for both (r, c) and (c, r)). A is not changed.
//   long mumpsSolve(long slot, real[int] x, real[int] b)
//       x = A^-1 b with the slot's last factorisation.
//   long mumpsSolveMany(long slot, real[int,int] X, real[int,int] B)
//       X = A^-1 B for all columns of B in one solve phase (the factors are read once).
//   long plasticTangent(matrix K, matrix B, real[int] coef, real[int] trace)
//       see its definition below.
//   long radialReturn(real[int] strain, real[int] state, real[int] material, real[int] trace,
//                     real[int] out)
//       see its definition below.
//
// The radial return is a loop of a few dozen flops per quadrature point; written as
// FreeFEM array operations it needs a quadrature-space interpolation per segment of the
// yield curve (to pick the segment), which cost 19 of its 21 ms at 14 k points (measured).
//
// MUMPS interface: MUMPS 5.5 Users' guide (Amestoy et al., mumps-solver.org), sections 5-6:
// JOB = -1 (init), 1 (analysis), 2 (factorisation), 3 (solve); centralised assembled input
// (ICNTL(5) = 0, ICNTL(18) = 0), automatic ordering (ICNTL(7) = 7). The sequential library's
// MPI stand-in is initialised by FreeFEM's MUMPS_seq plugin: load it first.
#include "ff++.hpp"
#include "dmumps_c.h"
#include "AFunction_ext.hpp"

#include <algorithm>
#include <cmath>

#include <map>
#include <string>
#include <vector>

namespace {

const MUMPS_INT JOB_INIT = -1, JOB_ANALYSE = 1, JOB_FACTORISE = 2, JOB_SOLVE = 3;
const MUMPS_INT USE_COMM_WORLD = -987654;

struct Slot {
  DMUMPS_STRUC_C id;
  bool initialised = false, analysed = false, factorised = false;
  std::vector< MUMPS_INT > irn, jcn;  // the analysed pattern, 1-based
  std::vector< size_t > diagonal;     // the entry of each diagonal term
  std::vector< double > values;
};
std::map< long, Slot > slots;

MUMPS_INT &icntl(Slot &s, int k) { return s.id.icntl[k - 1]; }

// Stops the FreeFEM run with a message (ErrorExec throws).
void refuse(const std::string &message) {
  cerr << "RuninSolver: " << message << endl;
  ErrorExec("RuninSolver", 1);
}

void fail(const char *what, const Slot &s) {
  refuse(std::string(what) + " failed, INFO(1) = " + std::to_string(s.id.info[0]) +
         ", INFO(2) = " + std::to_string(s.id.info[1]));
}

void call(Slot &s, MUMPS_INT job, const char *what) {
  s.id.job = job;
  icntl(s, 1) = 6;  // errors on the standard output, nothing else
  icntl(s, 2) = 0;
  icntl(s, 3) = 0;
  icntl(s, 4) = 0;
  icntl(s, 5) = 0;  // assembled matrix
  icntl(s, 7) = 7;  // ordering chosen by MUMPS
  icntl(s, 9) = 1;  // solve A x = b
  icntl(s, 18) = 0; // centralised input
  dmumps_c(&s.id);
  if (s.id.info[0] < 0) fail(what, s);
}

void addPairs(std::vector< double > &values, HashMatrix< int, double > *A, const KN< double > *pairs);

// A + diag(d) + the pairs (see mumpsFactorisePairs) factorised in `slot`.
long factorise(long slotNo, Matrice_Creuse< double > *matrix, KN< double > *diagonalAdd, const KN< double > *pairs) {
  HashMatrix< int, double > *A = matrix->pHM();
  if (!A || A->n != A->m || !A->half)
    refuse("mumpsFactorise needs a square symmetric matrix in half storage (assembled with sym = 1)");
  if (diagonalAdd->N() != A->n)
    refuse("mumpsFactorise: diagonal of size " + std::to_string(diagonalAdd->N()) +
           " for a matrix of size " + std::to_string(A->n));
  Slot &s = slots[slotNo];
  if (!s.initialised) {
    s.id.job = JOB_INIT;
    s.id.par = 1;
    s.id.sym = 1;
    s.id.comm_fortran = USE_COMM_WORLD;
    dmumps_c(&s.id);
    if (s.id.info[0] < 0) fail("initialisation", s);
    s.initialised = true;
  }
  // The pattern is compared entry by entry in the matrix's own order: matrices assembled by
  // the same varf list their entries in the same order.
  const size_t nnz = A->nnz;
  const int shift = 1 - A->fortran;
  bool same = s.analysed && s.id.n == A->n && s.irn.size() == nnz;
  for (size_t k = 0; same && k < nnz; ++k)
    same = s.irn[k] == A->i[k] + shift && s.jcn[k] == A->j[k] + shift;
  if (!same) {
    s.irn.resize(nnz);
    s.jcn.resize(nnz);
    s.diagonal.assign(A->n, nnz);
    for (size_t k = 0; k < nnz; ++k) {
      s.irn[k] = A->i[k] + shift;
      s.jcn[k] = A->j[k] + shift;
      if (A->i[k] == A->j[k]) s.diagonal[s.irn[k] - 1] = k;
    }
    for (int r = 0; r < A->n; ++r)
      if (s.diagonal[r] == nnz) refuse("mumpsFactorise: no diagonal entry in row " + std::to_string(r));
  }
  s.values.assign(A->aij, A->aij + nnz);
  for (int r = 0; r < A->n; ++r) s.values[s.diagonal[r]] += (*diagonalAdd)[r];
  if (pairs) addPairs(s.values, A, pairs);
  s.id.n = A->n;
  s.id.nnz = nnz;
  s.id.irn = s.irn.data();
  s.id.jcn = s.jcn.data();
  s.id.a = s.values.data();
  if (!same) {
    s.factorised = false;
    call(s, JOB_ANALYSE, "analysis");
    s.analysed = true;
  }
  call(s, JOB_FACTORISE, "factorisation");
  s.factorised = true;
  return same ? 0 : 1;
}

long mumpsFactorise(const long &slotNo, Matrice_Creuse< double > *const &matrix,
                    KN< double > *const &diagonalAdd) {
  return factorise(slotNo, matrix, diagonalAdd, nullptr);
}

long mumpsFactorisePairs(const long &slotNo, Matrice_Creuse< double > *const &matrix,
                         KN< double > *const &diagonalAdd, KN< double > *const &pairs) {
  return factorise(slotNo, matrix, diagonalAdd, pairs);
}

// The slot's factorisation for right-hand sides of size n (the caller `who` named in refusals).
Slot &factorisedSlot(long slotNo, long n, const char *who) {
  auto found = slots.find(slotNo);
  if (found == slots.end() || !found->second.factorised)
    refuse(std::string(who) + " on slot " + std::to_string(slotNo) + ", which holds no factorisation");
  Slot &s = found->second;
  if (n != s.id.n)
    refuse(std::string(who) + ": right-hand side of size " + std::to_string(n) + " for a matrix of size " +
           std::to_string(s.id.n));
  return s;
}

// Overwrites the m columns of rhs (leading dimension n) with the solutions.
void solveInPlace(Slot &s, double *rhs, long m) {
  s.id.nrhs = m;
  s.id.lrhs = s.id.n;
  s.id.rhs = rhs;
  call(s, JOB_SOLVE, "solve");
}

long mumpsSolve(const long &slotNo, KN< double > *const &x, KN< double > *const &b) {
  Slot &s = factorisedSlot(slotNo, b->N(), "mumpsSolve");
  x->resize(s.id.n);
  *x = *b;
  solveInPlace(s, (double *)*x, 1);
  return 0;
}

long mumpsSolveMany(const long &slotNo, KNM< double > *const &x, KNM< double > *const &b) {
  Slot &s = factorisedSlot(slotNo, b->N(), "mumpsSolveMany");
  const long n = b->N(), m = b->M();
  std::vector< double > work(n*m);
  for (long j = 0; j < m; ++j)
    for (long i = 0; i < n; ++i) work[i + n*j] = (*b)(i, j);
  solveInPlace(s, work.data(), m);
  x->resize(n, m);
  for (long j = 0; j < m; ++j)
    for (long i = 0; i < n; ++i) (*x)(i, j) = work[i + n*j];
  return 0;
}

// ---- The plastic part of the consistent tangent ----------------------------------------
//
// A row view of a sparse pattern: the entries of each row, sorted by column, with their
// positions in the matrix's own (COO) arrays. Built once per pattern and kept while the
// matrix's index arrays stay the same (compared in full: a few ms against the assembly).
struct Rows {
  std::vector< int > i, j;         // the pattern it was built for
  std::vector< size_t > start;     // row r holds entries start[r] .. start[r+1]-1
  std::vector< int > col;
  std::vector< size_t > pos;
};

bool samePattern(const Rows &rows, const HashMatrix< int, double > *A) {
  return rows.i.size() == A->nnz && std::equal(rows.i.begin(), rows.i.end(), A->i) &&
         std::equal(rows.j.begin(), rows.j.end(), A->j);
}

void index(Rows &rows, const HashMatrix< int, double > *A) {
  if (samePattern(rows, A)) return;
  const size_t nnz = A->nnz;
  rows.i.assign(A->i, A->i + nnz);
  rows.j.assign(A->j, A->j + nnz);
  rows.start.assign(A->n + 1, 0);
  for (size_t k = 0; k < nnz; ++k) rows.start[A->i[k] + 1]++;
  for (int r = 0; r < A->n; ++r) rows.start[r + 1] += rows.start[r];
  std::vector< size_t > fill(rows.start.begin(), rows.start.end() - 1);
  rows.col.resize(nnz);
  rows.pos.resize(nnz);
  for (size_t k = 0; k < nnz; ++k) {
    size_t at = fill[A->i[k]]++;
    rows.col[at] = A->j[k];
    rows.pos[at] = k;
  }
  for (int r = 0; r < A->n; ++r) {  // sort each row by column (rows are short)
    for (size_t a = rows.start[r] + 1; a < rows.start[r + 1]; ++a)
      for (size_t b = a; b > rows.start[r] && rows.col[b - 1] > rows.col[b]; --b) {
        std::swap(rows.col[b - 1], rows.col[b]);
        std::swap(rows.pos[b - 1], rows.pos[b]);
      }
  }
}

// Position of entry (r, c) in the COO arrays, or nnz if the pattern lacks it.
size_t entry(const Rows &rows, int r, int c) {
  auto first = rows.col.begin() + rows.start[r], last = rows.col.begin() + rows.start[r + 1];
  auto found = std::lower_bound(first, last, c);
  return (found != last && *found == c) ? rows.pos[found - rows.col.begin()] : rows.i.size();
}

Rows tangentRows, strainRows, pairRows;

// Adds pairs = [r0, c0, v0, r1, c1, v1, ...] to the values of A's entries (r, c), which A's
// pattern must hold; in half storage an entry off the diagonal stands for (r, c) and (c, r),
// so that a symmetric pair is given once.
void addPairs(std::vector< double > &values, HashMatrix< int, double > *A, const KN< double > *pairs) {
  if (pairs->N() % 3 != 0) refuse("mumpsFactorisePairs: pairs of " + std::to_string(pairs->N()) + " numbers, not triples");
  index(pairRows, A);
  for (long t = 0; t + 2 < pairs->N(); t += 3) {
    const int r = (int)(*pairs)[t], c = (int)(*pairs)[t + 1];
    if (r < 0 || c < 0 || r >= A->n || c >= A->n)
      refuse("mumpsFactorisePairs: entry (" + std::to_string(r) + ", " + std::to_string(c) + ") outside the matrix");
    size_t at = entry(pairRows, r, c);
    if (at == A->nnz && A->half) at = entry(pairRows, c, r);
    if (at == A->nnz)
      refuse("mumpsFactorisePairs: the pattern lacks entry (" + std::to_string(r) + ", " + std::to_string(c) + ")");
    values[at] += (*pairs)[t + 2];
  }
}

//   long plasticTangent(matrix K, matrix B, real[int] coef, real[int] trace)
//       Adds to K (holding the elastic stiffness) the plastic part of the consistent tangent,
//       sum over the quadrature points q of B_q' dD_q B_q, with B the strain matrices of the
//       ncomp stress components stacked ([B_1; ...; B_ncomp], nq rows each: the strain
//       component k at point q is row (k-1) nq + q times the displacement DOFs), and
//       dD = c1 (I - m m'/3) + c2 n n': coef = [c1 (nq) | c2 (nq) | n_1 (nq) | ... | n_ncomp
//       (nq)], trace = m (1 on the normal components). For the J2 return map c1 = -2 G (1 -
//       theta) w and c2 = -2 G thetab w (w the quadrature weight), since the consistent
//       tangent is K m m' + 2 G theta (I - m m'/3) - 2 G thetab n n'. Points with c1 = c2 = 0
//       (elastic) cost nothing. K in half storage gets each pair once. Returns the number of
//       plastic points.
long plasticTangent(Matrice_Creuse< double > *const &stiffness, Matrice_Creuse< double > *const &strains,
                    KN< double > *const &coef, KN< double > *const &trace) {
  HashMatrix< int, double > *K = stiffness->pHM(), *B = strains->pHM();
  if (!K || !B || K->n != K->m || B->m != K->n)
    refuse("plasticTangent needs a square tangent and strain matrices of as many columns");
  const int ncomp = trace->N();
  const int nq = ncomp > 0 ? B->n / ncomp : 0;
  if (ncomp == 0 || nq * ncomp != B->n || coef->N() != (long)nq * (2 + ncomp))
    refuse("plasticTangent: strain matrices of " + std::to_string(B->n) + " rows, " + std::to_string(ncomp) +
           " components and " + std::to_string(coef->N()) + " coefficients do not fit");
  index(tangentRows, K);
  index(strainRows, B);
  const double *c = *coef, *m = *trace;
  std::vector< int > dofs;
  std::vector< double > bk, bm, bn, local;
  long plastic = 0;
  for (int q = 0; q < nq; ++q) {
    const double c1 = c[q], c2 = c[nq + q];
    if (c1 == 0. && c2 == 0.) continue;
    ++plastic;
    // The DOFs of point q's strain rows, and the rows as dense vectors over them.
    dofs.clear();
    for (int k = 0; k < ncomp; ++k) {
      const int r = k * nq + q;
      for (size_t a = strainRows.start[r]; a < strainRows.start[r + 1]; ++a)
        if (std::find(dofs.begin(), dofs.end(), strainRows.col[a]) == dofs.end()) dofs.push_back(strainRows.col[a]);
    }
    const size_t nd = dofs.size();
    bk.assign(ncomp * nd, 0.);
    bm.assign(nd, 0.);
    bn.assign(nd, 0.);
    for (int k = 0; k < ncomp; ++k) {
      const int r = k * nq + q;
      const double nk = c[(2 + k) * nq + q];
      for (size_t a = strainRows.start[r]; a < strainRows.start[r + 1]; ++a) {
        const size_t d = std::find(dofs.begin(), dofs.end(), strainRows.col[a]) - dofs.begin();
        const double v = B->aij[strainRows.pos[a]];
        bk[k * nd + d] += v;
        bm[d] += m[k] * v;
        bn[d] += nk * v;
      }
    }
    // dK_q = c1 (sum_k b_k b_k' - b_m b_m' / 3) + c2 b_n b_n'.
    for (size_t a = 0; a < nd; ++a)
      for (size_t b = 0; b < nd; ++b) {
        if (K->half && dofs[b] > dofs[a]) continue;  // half storage: the lower triangle
        double v = -c1 * bm[a] * bm[b] / 3. + c2 * bn[a] * bn[b];
        for (int k = 0; k < ncomp; ++k) v += c1 * bk[k * nd + a] * bk[k * nd + b];
        size_t at = entry(tangentRows, dofs[a], dofs[b]);
        if (at == K->nnz && K->half) at = entry(tangentRows, dofs[b], dofs[a]);
        if (at == K->nnz)
          refuse("plasticTangent: the tangent's pattern lacks entry (" + std::to_string(dofs[a]) + ", " +
                 std::to_string(dofs[b]) + ")");
        K->aij[at] += v;
      }
  }
  return plastic;
}

//   long radialReturn(real[int] strain, real[int] state, real[int] material, real[int] trace,
//                     real[int] out)
//       The J2 radial return from the committed state at every quadrature point (Simo &
//       Hughes, Computational Inelasticity, 1998, box 3.1-3.2), the yield curve sigma_y(alpha)
//       piecewise linear. Arrays stack the ncomp stress components, nq values each (ncomp =
//       trace.n, the components as in the kinematics includes: dot products of two of them
//       are tensor contractions; trace = 1 on the normal components):
//         strain   = [e_1 | ... | e_ncomp]            the total strain of the iterate
//         state    = [ep_1 | ... | ep_ncomp | alpha]   committed plastic strain and
//                                                      accumulated equivalent plastic strain
//         material = [G, K, hmin, n, eps_0..eps_n-1, sigma_0..sigma_n-1, h_0..h_n-1]: shear
//                    and bulk moduli [MPa], the least hardening modulus of the tangent, and
//                    the curve's n points with the slope after each (h_n-1: past the last)
//         out      = [sigma_1 | ... | sigma_ncomp | n_1 | ... | n_ncomp | dgam | theta | thetab]
//       with the trial deviator s = 2 G dev(e - ep), q = sqrt(3/2) |s|, n = s / |s|, dgam the
//       root of q - 3 G dgam = sigma_y(alpha + dgam) on the segment it falls in (0 where the
//       trial state is elastic), theta = 1 - 3 G dgam / q, thetab = 1 / (1 + h / (3 G)) - (1 -
//       theta) where dgam > 0 (h the segment's slope, at least hmin) and sigma = theta s + K
//       tr(e) m. Returns the number of points that yield.
long radialReturn(KN< double > *const &strain, KN< double > *const &state, KN< double > *const &material,
                  KN< double > *const &trace, KN< double > *const &out) {
  const int ncomp = trace->N();
  const long nq = ncomp > 0 ? strain->N() / ncomp : 0;
  const double *mat = *material;
  const int nHard = material->N() > 4 ? (int)mat[3] : 0;
  if (ncomp == 0 || nq * ncomp != strain->N() || state->N() != nq * (ncomp + 1) ||
      out->N() != nq * (2 * ncomp + 3) || nHard < 1 || material->N() != 4 + 3 * nHard)
    refuse("radialReturn: " + std::to_string(strain->N()) + " strains, " + std::to_string(state->N()) +
           " state values, " + std::to_string(out->N()) + " outputs and " + std::to_string(material->N()) +
           " material values do not fit " + std::to_string(ncomp) + " components");
  const double G = mat[0], K = mat[1], hMin = mat[2];
  const double *hEps = mat + 4, *hSig = hEps + nHard, *hSlope = hSig + nHard;
  const double *e = *strain, *ep = *state, *alpha = ep + ncomp * nq, *m = *trace;
  double *sig = *out, *n = sig + ncomp * nq, *dgam = n + ncomp * nq, *theta = dgam + nq, *thetab = theta + nq;
  long yielding = 0;
  std::vector< double > s(ncomp);
  // The operations in the order of the FreeFEM array version this replaces (plasticity.idp
  // before), so that both give the same bits.
  for (long q = 0; q < nq; ++q) {
    double trE = 0.;
    for (int k = 0; k < ncomp; ++k) trE += m[k] * e[k * nq + q];
    double norm = 0.;
    for (int k = 0; k < ncomp; ++k) {
      s[k] = ((e[k * nq + q] - ep[k * nq + q]) + (-m[k] / 3.) * trE) * (2. * G);
      norm += s[k] * s[k];
    }
    norm = std::sqrt(norm) + 1.e-300;
    const double qTrial = norm * std::sqrt(1.5), a = alpha[q];
    double dg = 0., h = hSlope[nHard - 1];
    for (int k = 0; k < nHard; ++k) {
      const double lo = k == 0 ? -1.e30 : hEps[k] - 1.e-12, hi = k == nHard - 1 ? 1.e30 : hEps[k + 1] + 1.e-12;
      const double hk = hSlope[k];
      const double root = ((qTrial - a * hk) + (hk * hEps[k] - hSig[k])) * (1. / (3. * G + hk));
      if (root > 1.e-14 && a + root >= lo && a + root <= hi) {
        dg += root - dg;
        h += hk - h;
      }
    }
    const double th = (dg / qTrial) * (-3. * G) + 1.;
    dgam[q] = dg;
    theta[q] = th;
    thetab[q] = dg > 0. ? 1. / (1. + std::max(h, hMin) / (3. * G)) - (1. - th) : 0.;
    for (int k = 0; k < ncomp; ++k) {
      n[k * nq + q] = s[k] / norm;
      sig[k * nq + q] = th * s[k] + (m[k] * K) * trE;
    }
    if (dg > 0.) ++yielding;
  }
  return yielding;
}

}  // namespace

static void Load_Init() {
  Global.Add("mumpsFactorise", "(",
             new OneOperator3_< long, long, Matrice_Creuse< double > *, KN< double > * >(mumpsFactorise));
  Global.Add("mumpsFactorisePairs", "(",
             new OneOperator4_< long, long, Matrice_Creuse< double > *, KN< double > *, KN< double > * >(
                 mumpsFactorisePairs));
  Global.Add("mumpsSolve", "(",
             new OneOperator3_< long, long, KN< double > *, KN< double > * >(mumpsSolve));
  Global.Add("mumpsSolveMany", "(",
             new OneOperator3_< long, long, KNM< double > *, KNM< double > * >(mumpsSolveMany));
  Global.Add("plasticTangent", "(",
             new OneOperator4_< long, Matrice_Creuse< double > *, Matrice_Creuse< double > *, KN< double > *,
                                KN< double > * >(plasticTangent));
  Global.Add("radialReturn", "(",
             new OneOperator5_< long, KN< double > *, KN< double > *, KN< double > *, KN< double > *,
                                KN< double > * >(radialReturn));
}
LOADFUNC(Load_Init)
