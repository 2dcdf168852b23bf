#include "cartesianGrid.H"
#include "ListListOps.H"
#include "boundBox.H"
#include "emptyPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "PstreamBuffers.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"



namespace
{

using surface_bridge::Beyond;
using surface_bridge::Box;

// The box of every cell of this rank, stopping unless each is an
// axis-aligned box of 6 faces and 8 points.
std::vector<Box> axisAlignedBoxes
(
    const Foam::fvMesh& mesh,
    const Foam::string& entry,
    const Foam::string& instead
)
{
    using namespace Foam;
    const pointField& points = mesh.points();
    const labelListList& cellPoints = mesh.cellPoints();
    const cellList& cells = mesh.cells();
    std::vector<Box> boxes(mesh.nCells());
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
            boxes[celli].lower[d] = cb.min()[d];
            boxes[celli].upper[d] = cb.max()[d];
        }
    }
    if (returnReduce(notBox >= 0, orOp<bool>()))
    {
        FatalErrorInFunction
            << "Entry " << entry.c_str() << " needs a Cartesian lattice mesh (blockMesh"
            << " hex blocks of axis-aligned cells), but "
            << (notBox >= 0 ? "cell " + Foam::name(notBox) : word("a cell"))
            << " is not an axis-aligned box: use " << instead.c_str()
            << exit(FatalError);
    }
    return boxes;
}


// The distance below which two coordinates are one: 1e-6 of the smallest
// extent of any cell of any rank.
Foam::scalar nodeTolerance(const std::vector<Box>& boxes)
{
    using namespace Foam;
    scalar spanMin = GREAT;
    for (const Box& box : boxes)
    {
        for (direction d = 0; d < 3; ++d)
        {
            spanMin = min(spanMin, box.upper[d] - box.lower[d]);
        }
    }
    return 1e-6*returnReduce(spanMin, minOp<scalar>());
}


// The nodes of each direction: the distinct faces of the cells, of all ranks.
std::array<std::vector<double>, 3> latticeNodes
(
    const std::vector<Box>& boxes,
    const Foam::scalar tol
)
{
    using namespace Foam;
    std::array<std::vector<double>, 3> nodes;
    for (direction d = 0; d < 3; ++d)
    {
        std::vector<double> faces;
        faces.reserve(2*boxes.size());
        for (const Box& box : boxes)
        {
            faces.push_back(box.lower[d]);
            faces.push_back(box.upper[d]);
        }
        const std::vector<double> local(surface_bridge::distinctCoordinates(faces, tol));
        List<scalarList> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = scalarList(local.begin(), local.end());
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        const scalarList combined(ListListOps::combine<scalarList>(all, accessOp<scalarList>()));
        nodes[d] = surface_bridge::distinctCoordinates
        (
            std::vector<double>(combined.begin(), combined.end()),
            tol
        );
    }
    return nodes;
}


// What lies beyond each side: the patch types of its faces, counted over
// all ranks (processor faces are inside the grid).
std::array<Beyond, 6> sidesBeyond
(
    const Foam::fvMesh& mesh,
    const std::array<std::vector<double>, 3>& nodes
)
{
    using namespace Foam;
    const boundBox bb(mesh.points(), true);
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
                const std::vector<double>& x = nodes[d];
                if (mag(c[d] - bb.min()[d]) < 1e-3*(x[1] - x[0])) ++(*kind)[2*d];
                if (mag(c[d] - bb.max()[d]) < 1e-3*(x.back() - x[x.size() - 2])) ++(*kind)[2*d + 1];
            }
        }
    }
    for (labelList* kind : {&hold, &mirror, &periodic})
    {
        Pstream::listCombineGather(*kind, plusEqOp<label>());
        Pstream::listCombineScatter(*kind);
    }
    std::array<Beyond, 6> beyond;
    for (label s = 0; s < 6; ++s)
    {
        beyond[s] =
            (periodic[s] > 0 && hold[s] == 0 && mirror[s] == 0) ? Beyond::periodic
          : (mirror[s] > 0 && hold[s] == 0 && periodic[s] == 0) ? Beyond::mirror
          : Beyond::hold;
    }
    return beyond;
}


surface_bridge::CellLattice meshLattice(const Foam::fvMesh& mesh, const std::vector<Box>& boxes)
{
    const Foam::scalar tol = nodeTolerance(boxes);
    std::array<std::vector<double>, 3> nodes(latticeNodes(boxes, tol));
    const std::array<Beyond, 6> sides(sidesBeyond(mesh, nodes));
    return surface_bridge::CellLattice(std::move(nodes), tol, sides);
}


// One line of the log: the cells, their widths and the sides.
void report(const surface_bridge::CellLattice& lattice, const Foam::string& entry)
{
    using namespace Foam;
    const char* const names[] = {"held", "mirrored", "periodic"};
    Info<< "Cartesian grid of " << lattice.cells(0) << " x " << lattice.cells(1) << " x "
        << lattice.cells(2) << " cells of";
    for (direction d = 0; d < 3; ++d)
    {
        scalar wMin = GREAT, wMax = 0;
        for (label i = 0; i < lattice.cells(d); ++i)
        {
            wMin = min(wMin, lattice.width(d, i));
            wMax = max(wMax, lattice.width(d, i));
        }
        Info<< (d ? " x " : " ") << wMin;
        if (wMax - wMin > lattice.tolerance()) Info<< ".." << wMax;
    }
    Info<< " m for entry " << entry.c_str() << "; sides";
    for (label s = 0; s < 6; ++s)
    {
        Info<< ' ' << "xyz"[s/2] << (s % 2 ? "max " : "min ")
            << names[static_cast<int>(lattice.beyond(s/2, s % 2))];
    }
    Info<< endl;
}

}


Foam::cartesianGrid::cartesianGrid
(
    const fvMesh& mesh,
    const string& entry,
    const string& instead
)
:
    cartesianGrid(mesh, axisAlignedBoxes(mesh, entry, instead), entry, instead)
{}


Foam::cartesianGrid::cartesianGrid
(
    const fvMesh& mesh,
    const std::vector<surface_bridge::Box>& cellBoxes,
    const string& entry,
    const string& instead
)
:
    lattice_(meshLattice(mesh, cellBoxes)),
    active_(false),
    gridIndex_(),
    boxes_(Pstream::nProcs())
{
    const Vector<label> solutionD(mesh.solutionD());
    for (direction d = 0; d < 3; ++d)
    {
        active_[d] = solutionD[d] > 0;
    }
    indexCells(cellBoxes, entry, instead);
    report(lattice_, entry);
}


void Foam::cartesianGrid::indexCells
(
    const std::vector<surface_bridge::Box>& cellBoxes,
    const string& entry,
    const string& instead
)
{
    const label nCells = returnReduce(label(cellBoxes.size()), sumOp<label>());
    if (nCells != size())
    {
        FatalErrorInFunction
            << "Entry " << entry.c_str() << " needs a Cartesian lattice mesh filling its"
            << " bounding box (" << n(0) << " x " << n(1) << " x " << n(2)
            << " cells on its faces' coordinates), but it has " << nCells
            << " cells: use " << instead.c_str() << exit(FatalError);
    }
    std::string offGrid;
    std::vector<surface_bridge::CellLattice::Index> indices;
    try
    {
        indices = lattice_.cellIndices(cellBoxes);
    }
    catch (const surface_bridge::InputError& e)
    {
        offGrid = e.what();
    }
    if (returnReduce(!offGrid.empty(), orOp<bool>()))
    {
        FatalErrorInFunction
            << "Entry " << entry.c_str() << " needs a Cartesian lattice mesh, but "
            << (offGrid.empty() ? std::string("a cell of another rank is not one of its cells") : offGrid)
            << ": use " << instead.c_str() << exit(FatalError);
    }

    gridIndex_ = labelList(indices.begin(), indices.end());
    FixedList<label, 6>& box = boxes_[Pstream::myProcNo()];
    for (direction d = 0; d < 3; ++d)
    {
        box[d] = labelMax;
        box[3 + d] = -1;
    }
    for (const label g : gridIndex_)
    {
        const FixedList<label, 3> c(ijk(g));
        for (direction d = 0; d < 3; ++d)
        {
            box[d] = min(box[d], c[d]);
            box[3 + d] = max(box[3 + d], c[d]);
        }
    }
    Pstream::gatherList(boxes_);
    Pstream::scatterList(boxes_);
}


bool Foam::cartesianGrid::within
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
        if (hi - lo + 1 >= n(d)) continue;          // the whole grid line
        // Beyond a held or mirrored side lie copies of cells inside the
        // range already; beyond a periodic one, the other end's cells.
        const bool inRange =
            (lo <= c[d] && c[d] <= hi)
         || (periodicBeyond(d, false) && lo <= c[d] - n(d))
         || (periodicBeyond(d, true) && c[d] + n(d) <= hi);
        if (!inRange) return false;
    }
    return true;
}


Foam::labelList Foam::cartesianGrid::around(const direction d, const label reach) const
{
    const FixedList<label, 6>& box = boxes_[Pstream::myProcNo()];
    if (box[d] > box[3 + d]) return labelList();
    const label lo = box[d] - reach, hi = box[3 + d] + reach;
    if (hi - lo + 1 >= n(d)) return identity(n(d));
    DynamicList<label> indices(hi - lo + 1);
    for (label i = lo; i <= hi; ++i)
    {
        if ((i >= 0 && i < n(d)) || periodicBeyond(d, i >= 0))
        {
            indices.append(wrap(i, d));
        }
    }
    return labelList(std::move(indices));
}


Foam::labelList Foam::cartesianGrid::cellsAround(const FixedList<label, 3>& reach) const
{
    const labelList i(around(0, reach[0])), j(around(1, reach[1])), k(around(2, reach[2]));
    labelList cells(i.size()*j.size()*k.size());
    label count = 0;
    for (const label kk : k)
        for (const label jj : j)
            for (const label ii : i)
                cells[count++] = label(lattice_.cellIndex(ii, jj, kk));
    return cells;
}


const Foam::cartesianGrid::exchange& Foam::cartesianGrid::exchangeFor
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


Foam::scalarField Foam::cartesianGrid::gather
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
