#include "heightFunctionCurvature.H"
#include "fvMesh.H"
#include "boundBox.H"
#include "emptyPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace interfaceCurvatures
{
    defineTypeNameAndDebug(heightFunction, 0);
    addToRunTimeSelectionTable(interfaceCurvature, heightFunction, dictionary);
}
}


Foam::interfaceCurvatures::heightFunction::heightFunction(const dictionary& dict)
:
    dictName_(dict.name()),
    pureTolerance_(dict.lookupOrDefault<scalar>("pureTolerance", 1e-6)),
    maxColumnCells_(dict.lookupOrDefault<label>("maxColumnCells", 5)),
    fallback_
    (
        dict.lookupOrDefault<label>("alphaSmoothingPasses", 24),
        dict.lookupOrDefault<label>("curvatureSmoothingPasses", 8)
    ),
    gridFound_(false),
    n_(1),
    h_(1),
    active_(false),
    side_(0)
{
    if (pureTolerance_ <= 0 || pureTolerance_ >= 0.5 || maxColumnCells_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "curvature heightFunction: pureTolerance must be in (0, 0.5) and"
            << " maxColumnCells >= 1 (have " << pureTolerance_ << ", "
            << maxColumnCells_ << ")" << exit(FatalIOError);
    }
}


void Foam::interfaceCurvatures::heightFunction::findGrid(const fvMesh& mesh) const
{
    // A uniform Cartesian mesh: every cell an axis-aligned box of 6 faces
    // and 8 points with the same size, all of them filling the mesh's
    // bounding box.
    const pointField& points = mesh.points();
    const boundBox bb(points, true);
    const labelListList& cellPoints = mesh.cellPoints();
    const cellList& cells = mesh.cells();

    scalarField hMin(3, GREAT);
    scalarField hMax(3, -GREAT);
    label notBox = -1;
    forAll(cells, celli)
    {
        const labelList& cp = cellPoints[celli];
        if (cells[celli].size() != 6 || cp.size() != 8)
        {
            notBox = celli;
            break;
        }
        const boundBox cb(points, cp, false);
        const vector span(cb.span());
        for (const label pointi : cp)
        {
            for (direction d = 0; d < 3; ++d)
            {
                const scalar x = points[pointi][d];
                if
                (
                    mag(x - cb.min()[d]) > 1e-6*span[d]
                 && mag(x - cb.max()[d]) > 1e-6*span[d]
                )
                {
                    notBox = celli;
                }
            }
        }
        for (direction d = 0; d < 3; ++d)
        {
            hMin[d] = min(hMin[d], span[d]);
            hMax[d] = max(hMax[d], span[d]);
        }
    }
    if (returnReduce(notBox >= 0, orOp<bool>()))
    {
        FatalErrorInFunction
            << "Entry 'curvature heightFunction' in " << dictName_
            << " needs a uniform Cartesian mesh (blockMesh hex blocks of one"
            << " cell size), but "
            << (notBox >= 0 ? "cell " + Foam::name(notBox) : word("a cell"))
            << " is not an axis-aligned box: use 'curvature smoothedAlpha'"
            << exit(FatalError);
    }
    Pstream::listCombineGather(hMin, minEqOp<scalar>());
    Pstream::listCombineScatter(hMin);
    Pstream::listCombineGather(hMax, maxEqOp<scalar>());
    Pstream::listCombineScatter(hMax);

    const Vector<label> solutionD(mesh.solutionD());
    label nTotal = 1;
    for (direction d = 0; d < 3; ++d)
    {
        h_[d] = 0.5*(hMin[d] + hMax[d]);
        n_[d] = label(std::round(bb.span()[d]/h_[d]));
        active_[d] = solutionD[d] > 0;
        if
        (
            hMax[d] - hMin[d] > 1e-6*hMax[d]
         || mag(n_[d]*h_[d] - bb.span()[d]) > 1e-6*h_[d]*n_[d]
        )
        {
            FatalErrorInFunction
                << "Entry 'curvature heightFunction' in " << dictName_
                << " needs a uniform Cartesian mesh, but the cells' size in"
                << " direction " << label(d) << " ranges over " << hMin[d]
                << " .. " << hMax[d] << " m (mesh " << bb.span()[d]
                << " m across): use 'curvature smoothedAlpha'"
                << exit(FatalError);
        }
        nTotal *= n_[d];
    }
    if (returnReduce(mesh.nCells(), sumOp<label>()) != nTotal)
    {
        FatalErrorInFunction
            << "Entry 'curvature heightFunction' in " << dictName_
            << " needs a uniform Cartesian mesh filling its bounding box ("
            << n_[0] << " x " << n_[1] << " x " << n_[2] << " cells), but it has "
            << returnReduce(mesh.nCells(), sumOp<label>())
            << " cells: use 'curvature smoothedAlpha'" << exit(FatalError);
    }

    gridIndex_.setSize(mesh.nCells());
    label offGrid = -1;
    forAll(mesh.cellCentres(), celli)
    {
        const point& c = mesh.cellCentres()[celli];
        FixedList<label, 3> ijk;
        for (direction d = 0; d < 3; ++d)
        {
            const scalar x = (c[d] - bb.min()[d])/h_[d] - 0.5;
            ijk[d] = label(std::round(x));
            if (mag(x - ijk[d]) > 1e-3 || ijk[d] < 0 || ijk[d] >= n_[d])
            {
                offGrid = celli;
            }
        }
        gridIndex_[celli] = ijk[0] + n_[0]*(ijk[1] + n_[1]*ijk[2]);
    }
    if (returnReduce(offGrid >= 0, orOp<bool>()))
    {
        FatalErrorInFunction
            << "Entry 'curvature heightFunction' in " << dictName_
            << " needs a uniform Cartesian mesh, but a cell centre is not on"
            << " the grid of its bounding box: use 'curvature smoothedAlpha'"
            << exit(FatalError);
    }

    // What lies beyond each side: the patch types of its faces.
    labelList hold(6, 0), mirror(6, 0), periodic(6, 0);
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        labelList* kind = &hold;
        if (isA<emptyPolyPatch>(pp))
        {
            continue;
        }
        else if (isA<cyclicPolyPatch>(pp) || isA<processorCyclicPolyPatch>(pp))
        {
            kind = &periodic;
        }
        else if (isA<processorPolyPatch>(pp))
        {
            continue;
        }
        else if (isA<symmetryPlanePolyPatch>(pp) || isA<symmetryPolyPatch>(pp))
        {
            kind = &mirror;
        }
        for (const point& c : pp.faceCentres())
        {
            for (direction d = 0; d < 3; ++d)
            {
                if (mag(c[d] - bb.min()[d]) < 1e-3*h_[d]) ++(*kind)[2*d];
                if (mag(c[d] - bb.max()[d]) < 1e-3*h_[d]) ++(*kind)[2*d + 1];
            }
        }
    }
    for (labelList* kind : {&hold, &mirror, &periodic})
    {
        Pstream::listCombineGather(*kind, plusEqOp<label>());
        Pstream::listCombineScatter(*kind);
    }
    const char* const names[] = {"held", "mirrored", "periodic"};
    Info<< "Height-function curvature on a uniform grid of " << n_[0] << " x "
        << n_[1] << " x " << n_[2] << " cells of " << h_[0] << " x " << h_[1]
        << " x " << h_[2] << " m; sides";
    for (label s = 0; s < 6; ++s)
    {
        side_[s] =
            (periodic[s] > 0 && hold[s] == 0 && mirror[s] == 0) ? 2
          : (mirror[s] > 0 && hold[s] == 0 && periodic[s] == 0) ? 1
          : 0;
        Info<< ' ' << "xyz"[s/2] << (s % 2 ? "max " : "min ") << names[side_[s]];
    }
    Info<< endl;
    gridFound_ = true;
}


Foam::label Foam::interfaceCurvatures::heightFunction::wrap
(
    const label i,
    const label d
) const
{
    const label n = n_[d];
    if (i >= 0 && i < n)
    {
        return i;
    }
    switch (side_[2*d + (i < 0 ? 0 : 1)])
    {
        case 2:
        {
            const label j = i % n;
            return j < 0 ? j + n : j;
        }
        case 1:
        {
            // Mirrored about the boundary face: -1 -> 0, n -> n - 1.
            label j = i % (2*n);
            if (j < 0) j += 2*n;
            return j < n ? j : 2*n - 1 - j;
        }
        default:
            return i < 0 ? 0 : n - 1;
    }
}


Foam::label Foam::interfaceCurvatures::heightFunction::index
(
    const label i,
    const label j,
    const label k
) const
{
    return wrap(i, 0) + n_[0]*(wrap(j, 1) + n_[1]*wrap(k, 2));
}


bool Foam::interfaceCurvatures::heightFunction::columnHeight
(
    const scalarField& a,
    const FixedList<label, 3>& ijk,
    const label d,
    const label s,
    scalar& H
) const
{
    // The column from the gas end to the metal end: with the metal on the
    // +d side (s > 0) the low end is pure gas, else pure metal.
    const scalar tol = pureTolerance_;
    FixedList<label, 3> c(ijk);
    auto value = [&](const label r)
    {
        c[d] = ijk[d] + r;
        return min(max(a[index(c[0], c[1], c[2])], scalar(0)), scalar(1));
    };
    auto isLowEnd = [&](const scalar v) { return s > 0 ? v <= tol : v >= 1 - tol; };
    auto isHighEnd = [&](const scalar v) { return s > 0 ? v >= 1 - tol : v <= tol; };

    label lo = 0;
    while (!isLowEnd(value(lo)))
    {
        if (--lo < -maxColumnCells_) return false;
    }
    label hi = 0;
    while (!isHighEnd(value(hi)))
    {
        if (++hi > maxColumnCells_) return false;
    }
    scalar metal = 0;
    for (label r = lo; r <= hi; ++r)
    {
        metal += value(r);
    }
    // Distance of the interface from the low face of cell lo, in cells.
    const scalar fromLow = s > 0 ? (hi - lo + 1) - metal : metal;
    H = (lo - 0.5 + fromLow)*h_[d];
    return true;
}


bool Foam::interfaceCurvatures::heightFunction::cellCurvature
(
    const scalarField& a,
    const FixedList<label, 3>& ijk,
    scalar& kappa
) const
{
    // Youngs' normal: (1 2 1)-weighted central differences of alpha.
    vector g(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (!active_[d]) continue;
        for (label o1 = -1; o1 <= 1; ++o1)
        {
            for (label o2 = -1; o2 <= 1; ++o2)
            {
                FixedList<label, 3> off(0);
                const direction t1 = (d + 1) % 3, t2 = (d + 2) % 3;
                if (!active_[t1] && o1 != 0) continue;
                if (!active_[t2] && o2 != 0) continue;
                off[t1] = o1;
                off[t2] = o2;
                const scalar w = (o1 == 0 ? 2 : 1)*(o2 == 0 ? 2 : 1);
                FixedList<label, 3> p(ijk), m(ijk);
                for (direction e = 0; e < 3; ++e)
                {
                    p[e] += off[e];
                    m[e] += off[e];
                }
                p[d] += 1;
                m[d] -= 1;
                g[d] += w*(a[index(p[0], p[1], p[2])] - a[index(m[0], m[1], m[2])])/h_[d];
            }
        }
    }

    // The active directions by the size of the normal's component.
    DynamicList<direction> order(3);
    for (direction d = 0; d < 3; ++d)
    {
        if (active_[d]) order.append(d);
    }
    if (order.size() < 2)
    {
        kappa = 0;      // 1-D: a flat interface
        return true;
    }
    std::sort
    (
        order.begin(), order.end(),
        [&](const direction x, const direction y) { return mag(g[x]) > mag(g[y]); }
    );

    for (const direction d : order)
    {
        if (g[d] == 0) break;
        const label s = g[d] > 0 ? 1 : -1;
        DynamicList<direction> across(2);
        for (const direction t : order)
        {
            if (t != d) across.append(t);
        }
        // Heights in the 3 (or 3 x 3) columns around the cell.
        scalar H[3][3];
        bool complete = true;
        const label m2 = across.size() == 2 ? 1 : 0;
        for (label o1 = -1; o1 <= 1 && complete; ++o1)
        {
            for (label o2 = -m2; o2 <= m2 && complete; ++o2)
            {
                FixedList<label, 3> c(ijk);
                c[across[0]] += o1;
                if (m2) c[across[1]] += o2;
                complete = columnHeight(a, c, d, s, H[o1 + 1][o2 + 1]);
            }
        }
        if (!complete) continue;
        // Consistent: every height within two cells of the centre column's.
        for (label o1 = 0; o1 < 3 && complete; ++o1)
        {
            for (label o2 = 1 - m2; o2 <= 1 + m2; ++o2)
            {
                if (mag(H[o1][o2] - H[1][1]) > 2*h_[d]) complete = false;
            }
        }
        if (!complete) continue;

        const scalar hx = h_[across[0]];
        const scalar Hx = (H[2][1] - H[0][1])/(2*hx);
        const scalar Hxx = (H[2][1] - 2*H[1][1] + H[0][1])/sqr(hx);
        if (!m2)
        {
            kappa = s*Hxx/pow(1 + sqr(Hx), 1.5);
        }
        else
        {
            const scalar hy = h_[across[1]];
            const scalar Hy = (H[1][2] - H[1][0])/(2*hy);
            const scalar Hyy = (H[1][2] - 2*H[1][1] + H[1][0])/sqr(hy);
            const scalar Hxy = (H[2][2] - H[2][0] - H[0][2] + H[0][0])/(4*hx*hy);
            kappa =
                s*(Hxx*(1 + sqr(Hy)) + Hyy*(1 + sqr(Hx)) - 2*Hxy*Hx*Hy)
               /pow(1 + sqr(Hx) + sqr(Hy), 1.5);
        }
        return true;
    }
    return false;
}


Foam::tmp<Foam::volScalarField>
Foam::interfaceCurvatures::heightFunction::curvature
(
    const volScalarField& alpha,
    const dimensionedScalar& deltaN
) const
{
    const fvMesh& mesh = alpha.mesh();
    if (!gridFound_)
    {
        findGrid(mesh);
    }
    const label nx = n_[0], nxy = n_[0]*n_[1];
    const label N = nxy*n_[2];
    auto ijkOf = [&](const label g)
    {
        FixedList<label, 3> ijk;
        ijk[0] = g % nx;
        ijk[1] = (g/nx) % n_[1];
        ijk[2] = g/nxy;
        return ijk;
    };
    auto gather = [&](const scalarField& local)
    {
        scalarField all(N, Zero);
        forAll(gridIndex_, celli)
        {
            all[gridIndex_[celli]] = local[celli];
        }
        if (Pstream::parRun())
        {
            Pstream::listCombineGather(all, plusEqOp<scalar>());
            Pstream::listCombineScatter(all);
        }
        return all;
    };
    // The cells of the 3x3(x3) block around g (active directions only).
    FixedList<label, 26> nbs;
    auto block = [&](const label g)
    {
        const FixedList<label, 3> c(ijkOf(g));
        const label r0 = active_[0] ? 1 : 0, r1 = active_[1] ? 1 : 0, r2 = active_[2] ? 1 : 0;
        label count = 0;
        for (label o0 = -r0; o0 <= r0; ++o0)
            for (label o1 = -r1; o1 <= r1; ++o1)
                for (label o2 = -r2; o2 <= r2; ++o2)
                    if (o0 || o1 || o2) nbs[count++] = index(c[0] + o0, c[1] + o1, c[2] + o2);
        return count;
    };

    const scalarField a(gather(alpha.primitiveField()));

    // 0: none yet, 1: from its own heights, 2: an interface cell without.
    List<char> state(N, char(0));
    scalarField k(N, Zero);
    DynamicList<label> failed;
    forAll(a, g)
    {
        if (a[g] > pureTolerance_ && a[g] < 1 - pureTolerance_)
        {
            if (cellCurvature(a, ijkOf(g), k[g]))
            {
                state[g] = 1;
            }
            else
            {
                state[g] = 2;
                failed.append(g);
            }
        }
    }

    // The mean curvature of the cells of g's block whose state lies in
    // [lo, hi], and (count) how many there are.
    auto blockMean = [&](const label g, const char lo, const char hi, label& count)
    {
        scalar sum = 0;
        count = 0;
        const label nb = block(g);
        for (label b = 0; b < nb; ++b)
        {
            if (state[nbs[b]] >= lo && state[nbs[b]] <= hi)
            {
                sum += k[nbs[b]];
                ++count;
            }
        }
        return count ? sum/count : scalar(0);
    };

    // Failed interface cells: the mean of their neighbours', else the
    // smoothed-alpha curvature. Every rank has the whole field, so all
    // take the same decisions.
    DynamicList<label> unresolved;
    scalarField filled(failed.size(), Zero);
    forAll(failed, fi)
    {
        label count = 0;
        filled[fi] = blockMean(failed[fi], 1, 1, count);
        if (!count) unresolved.append(failed[fi]);
    }
    forAll(failed, fi)
    {
        k[failed[fi]] = filled[fi];
    }
    if (unresolved.size())
    {
        const scalarField smooth
        (
            gather(fallback_.curvature(alpha, deltaN)().primitiveField())
        );
        for (const label g : unresolved)
        {
            k[g] = smooth[g];
        }
    }
    if (debug)
    {
        label interface = 0, sharpFailed = 0;
        forAll(state, g)
        {
            if (state[g] != 0) ++interface;
            if (state[g] == 2 && a[g] > 0.01 && a[g] < 0.99) ++sharpFailed;
        }
        Info<< "heightFunction: " << interface << " interface cells, "
            << failed.size() << " without heights (" << sharpFailed
            << " of them with 0.01 < alpha < 0.99), " << unresolved.size()
            << " from smoothedAlpha" << endl;
    }

    // Two cells into the pure cells beside the interface: each sweep the
    // cells without a curvature next to those with one.
    DynamicList<label> front;
    forAll(state, g)
    {
        if (state[g] != 0) front.append(g);
    }
    List<char> queued(N, char(0));
    for (label sweep = 0; sweep < 2; ++sweep)
    {
        DynamicList<label> next;
        for (const label g : front)
        {
            const label nb = block(g);
            for (label b = 0; b < nb; ++b)
            {
                if (state[nbs[b]] == 0 && !queued[nbs[b]])
                {
                    queued[nbs[b]] = 1;
                    next.append(nbs[b]);
                }
            }
        }
        scalarField values(next.size(), Zero);
        forAll(next, ni)
        {
            label count = 0;
            values[ni] = blockMean(next[ni], 1, 3, count);
        }
        forAll(next, ni)
        {
            k[next[ni]] = values[ni];
            state[next[ni]] = 3;
        }
        front.transfer(next);
    }

    tmp<volScalarField> tkappa(zeroCurvature(mesh));
    scalarField& kappa = tkappa.ref().primitiveFieldRef();
    forAll(gridIndex_, celli)
    {
        kappa[celli] = k[gridIndex_[celli]];
    }
    tkappa.ref().correctBoundaryConditions();
    return tkappa;
}
