#include "uniformGrid.H"
#include "boundBox.H"
#include "emptyPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "PstreamBuffers.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"


Foam::uniformGrid::uniformGrid
(
    const fvMesh& mesh,
    const string& entry,
    const string& instead
)
:
    n_(1),
    h_(1),
    active_(false),
    side_(side::hold),
    gridIndex_(mesh.nCells()),
    boxes_(Pstream::nProcs())
{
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
            << "Entry " << entry.c_str() << " needs a uniform Cartesian mesh (blockMesh"
            << " hex blocks of one cell size), but "
            << (notBox >= 0 ? "cell " + Foam::name(notBox) : word("a cell"))
            << " is not an axis-aligned box: use " << instead.c_str()
            << exit(FatalError);
    }
    Pstream::listCombineGather(hMin, minEqOp<scalar>());
    Pstream::listCombineScatter(hMin);
    Pstream::listCombineGather(hMax, maxEqOp<scalar>());
    Pstream::listCombineScatter(hMax);

    const Vector<label> solutionD(mesh.solutionD());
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
                << "Entry " << entry.c_str() << " needs a uniform Cartesian mesh, but"
                << " the cells' size in direction " << label(d) << " ranges over "
                << hMin[d] << " .. " << hMax[d] << " m (mesh " << bb.span()[d]
                << " m across): use " << instead.c_str() << exit(FatalError);
        }
    }
    if (returnReduce(mesh.nCells(), sumOp<label>()) != size())
    {
        FatalErrorInFunction
            << "Entry " << entry.c_str() << " needs a uniform Cartesian mesh filling its"
            << " bounding box (" << n_[0] << " x " << n_[1] << " x " << n_[2]
            << " cells), but it has " << returnReduce(mesh.nCells(), sumOp<label>())
            << " cells: use " << instead.c_str() << exit(FatalError);
    }

    FixedList<label, 6>& box = boxes_[Pstream::myProcNo()];
    for (direction d = 0; d < 3; ++d)
    {
        box[d] = labelMax;
        box[3 + d] = -1;
    }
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
        for (direction d = 0; d < 3; ++d)
        {
            box[d] = min(box[d], ijk[d]);
            box[3 + d] = max(box[3 + d], ijk[d]);
        }
    }
    Pstream::gatherList(boxes_);
    Pstream::scatterList(boxes_);
    if (returnReduce(offGrid >= 0, orOp<bool>()))
    {
        FatalErrorInFunction
            << "Entry " << entry.c_str() << " needs a uniform Cartesian mesh, but a cell"
            << " centre is not on the grid of its bounding box: use " << instead.c_str()
            << exit(FatalError);
    }

    // What lies beyond each side: the patch types of its faces, counted
    // over all ranks (processor faces are inside the grid).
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
    Info<< "Uniform grid of " << n_[0] << " x " << n_[1] << " x " << n_[2]
        << " cells of " << h_[0] << " x " << h_[1] << " x " << h_[2]
        << " m for entry " << entry.c_str() << "; sides";
    for (label s = 0; s < 6; ++s)
    {
        side_[s] =
            (periodic[s] > 0 && hold[s] == 0 && mirror[s] == 0) ? side::periodic
          : (mirror[s] > 0 && hold[s] == 0 && periodic[s] == 0) ? side::mirror
          : side::hold;
        Info<< ' ' << "xyz"[s/2] << (s % 2 ? "max " : "min ")
            << names[static_cast<int>(side_[s])];
    }
    Info<< endl;
}


Foam::label Foam::uniformGrid::wrap(const label i, const direction d) const
{
    const label n = n_[d];
    if (i >= 0 && i < n)
    {
        return i;
    }
    switch (side_[2*d + (i < 0 ? 0 : 1)])
    {
        case side::periodic:
        {
            const label j = i % n;
            return j < 0 ? j + n : j;
        }
        case side::mirror:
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


Foam::FixedList<Foam::label, 3> Foam::uniformGrid::ijk(const label g) const
{
    FixedList<label, 3> c;
    c[0] = g % n_[0];
    c[1] = (g/n_[0]) % n_[1];
    c[2] = g/(n_[0]*n_[1]);
    return c;
}


bool Foam::uniformGrid::within
(
    const FixedList<label, 3>& c,
    const label proc,
    const FixedList<label, 3>& reach
) const
{
    const FixedList<label, 6>& box = boxes_[proc];
    for (direction d = 0; d < 3; ++d)
    {
        const label lo = box[d] - reach[d], hi = box[3 + d] + reach[d];
        if (box[d] > box[3 + d]) return false;      // a rank without cells
        if (hi - lo + 1 >= n_[d]) continue;         // the whole grid line
        // Beyond a held or mirrored side lie copies of cells inside the
        // range already; beyond a periodic one, the other end's cells.
        const bool inRange =
            (lo <= c[d] && c[d] <= hi)
         || (side_[2*d] == side::periodic && lo <= c[d] - n_[d])
         || (side_[2*d + 1] == side::periodic && c[d] + n_[d] <= hi);
        if (!inRange) return false;
    }
    return true;
}


Foam::labelList Foam::uniformGrid::around(const direction d, const label reach) const
{
    const FixedList<label, 6>& box = boxes_[Pstream::myProcNo()];
    if (box[d] > box[3 + d]) return labelList();
    const label lo = box[d] - reach, hi = box[3 + d] + reach;
    if (hi - lo + 1 >= n_[d]) return identity(n_[d]);
    DynamicList<label> indices(hi - lo + 1);
    for (label i = lo; i <= hi; ++i)
    {
        const bool periodicBeyond = side_[2*d + (i < 0 ? 0 : 1)] == side::periodic;
        if ((i >= 0 && i < n_[d]) || periodicBeyond)
        {
            indices.append(wrap(i, d));
        }
    }
    return labelList(std::move(indices));
}


Foam::labelList Foam::uniformGrid::cellsAround(const FixedList<label, 3>& reach) const
{
    const labelList i(around(0, reach[0])), j(around(1, reach[1])), k(around(2, reach[2]));
    labelList cells(i.size()*j.size()*k.size());
    label count = 0;
    for (const label kk : k)
        for (const label jj : j)
            for (const label ii : i)
                cells[count++] = ii + n_[0]*(jj + n_[1]*kk);
    return cells;
}


const Foam::uniformGrid::exchange& Foam::uniformGrid::exchangeFor
(
    const FixedList<label, 3>& reach
) const
{
    const std::array<label, 3> key{{reach[0], reach[1], reach[2]}};
    auto found = exchanges_.find(key);
    if (found != exchanges_.end()) return found->second;

    // Once per reach: who needs which of this rank's cells, and which
    // grid cells each rank's values will be for.
    exchange& x = exchanges_[key];
    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    List<DynamicList<label>> send(nProcs);
    forAll(gridIndex_, celli)
    {
        const FixedList<label, 3> c(ijk(gridIndex_[celli]));
        for (label proc = 0; proc < nProcs; ++proc)
        {
            if (proc != me && within(c, proc, reach)) send[proc].append(celli);
        }
    }
    x.send.setSize(nProcs);
    x.receive.setSize(nProcs);
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        x.send[proc].transfer(send[proc]);
        if (x.send[proc].size())
        {
            UOPstream toProc(proc, buffers);
            toProc << labelList(UIndirectList<label>(gridIndex_, x.send[proc]));
        }
    }
    labelList receivedBytes;
    buffers.finishedSends(receivedBytes);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (receivedBytes[proc] > 0)
        {
            UIPstream fromProc(proc, buffers);
            fromProc >> x.receive[proc];
        }
    }
    return x;
}


Foam::scalarField Foam::uniformGrid::gather
(
    const scalarField& local,
    const FixedList<label, 3>& reach
) const
{
    scalarField all(size(), Zero);
    UIndirectList<scalar>(all, gridIndex_) = local;
    if (Pstream::parRun())
    {
        const exchange& x = exchangeFor(reach);
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        forAll(x.send, proc)
        {
            if (x.send[proc].size())
            {
                UOPstream toProc(proc, buffers);
                toProc << scalarList(UIndirectList<scalar>(local, x.send[proc]));
            }
        }
        buffers.finishedSends();
        forAll(x.receive, proc)
        {
            if (x.receive[proc].size())
            {
                UIPstream fromProc(proc, buffers);
                const scalarList values(fromProc);
                UIndirectList<scalar>(all, x.receive[proc]) = values;
            }
        }
    }
    return all;
}
