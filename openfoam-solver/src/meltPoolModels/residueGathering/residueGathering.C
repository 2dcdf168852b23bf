#include "residueGathering.H"
#include "cellNeighbours.H"
#include "syncTools.H"

namespace
{
    // A metal cell: one half, as the metalDispersion function object and
    // the bridge count metal.
    constexpr Foam::scalar metalCell = 0.5;
}


Foam::residueGathering::residueGathering
(
    const fvMesh& mesh,
    const meltingModel& melting,
    const label reach
)
:
    mesh_(mesh),
    melting_(melting),
    reach_(reach),
    moved_
    (
        IOobject
        (
            "residueGathered", mesh.time().timeName(), "uniform", mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        dimensionedScalar(dimVolume, Zero)
    )
{
    if (reach_ < 2)
    {
        FatalErrorInFunction
            << "residueReach " << reach_ << " of system/fvSolution's alpha.metal entry:"
            << " the residue is at least 2 face steps from a metal cell, so nothing would move;"
            << " give 2 or more (default 10)" << exit(FatalError);
    }
}


Foam::tmp<Foam::surfaceScalarField> Foam::residueGathering::flux
(
    const volScalarField& alpha,
    const volScalarField& T,
    const dimensionedScalar& deltaT
)
{
    const scalarField& a = alpha.primitiveField();
    const scalarField& V = mesh_.V().field();
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    const label nInternal = mesh_.nInternalFaces();

    // Each cell's distance in face steps from the nearest metal cell (0 in
    // it, 1 beside it), counted to reach_; beyond, reach_ + 1.
    scalarField steps(a.size(), reach_ + 1);
    boolList front(a.size());
    forAll(a, celli)
    {
        front[celli] = a[celli] > metalCell;
        if (front[celli]) steps[celli] = 0;
    }
    for (label k = 1; k <= reach_; ++k)
    {
        const boolList beside(besideSet(mesh_, front));
        forAll(a, celli)
        {
            front[celli] = beside[celli] && steps[celli] > k;
            if (front[celli]) steps[celli] = k;
        }
    }
    // Every face between two cells, once: an internal face's owner and
    // neighbour, or a coupled face's cell and, as nCells + its boundary
    // index, the cell across (whose values syncTools swaps in).
    const label nCells = a.size();
    DynamicList<labelPair> pairs(mesh_.nFaces());
    DynamicList<label> faces(mesh_.nFaces());
    forAll(neighbour, facei)
    {
        pairs.append(labelPair(owner[facei], neighbour[facei]));
        faces.append(facei);
    }
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                pairs.append(labelPair(pp.faceCells()[i], nCells + pp.start() + i - nInternal));
                faces.append(pp.start() + i);
            }
        }
    }
    // A cell list followed by the values of the cells across the coupled faces.
    const auto withAcross = [&](const scalarField& cellValues)
    {
        scalarList across;
        syncTools::swapBoundaryCellList(mesh_, cellValues, across);
        scalarField values(cellValues);
        values.append(across);
        return values;
    };
    const auto local = [nCells](const label c) { return c < nCells; };

    // How many face neighbours are a step nearer the metal: the cell's
    // shares.
    const scalarField stepsBoth(withAcross(steps));
    scalarField nearer(nCells, 0);
    for (const labelPair& f : pairs)
    {
        if (stepsBoth[f.second()] < stepsBoth[f.first()]) nearer[f.first()] += 1;
        if (local(f.second()) && stepsBoth[f.first()] < stepsBoth[f.second()]) nearer[f.second()] += 1;
    }

    // The share of its metal a residue cell (two or more steps from the
    // metal, within reach, its metal molten) gives to each nearer
    // neighbour this step.
    scalarField share(nCells, 0);
    forAll(a, celli)
    {
        if
        (
            a[celli] > 0 && steps[celli] >= 2 && steps[celli] <= reach_
         && melting_.liquidFraction(T[celli]) > 0.5 && nearer[celli] > 0
        )
        {
            share[celli] = a[celli]*V[celli]/nearer[celli];
        }
    }
    const scalarField shareBoth(withAcross(share));

    // The share offered across a face (positive: from its first cell to
    // its second).
    const auto offered = [&](const labelPair& f)
    {
        const label from = f.first(), to = f.second();
        return (shareBoth[from] > 0 && stepsBoth[to] < stepsBoth[from]) ? shareBoth[from]
             : (shareBoth[to] > 0 && stepsBoth[from] < stepsBoth[to]) ? -shareBoth[to] : 0;
    };

    // What each cell is offered, and the fraction of it that fits.
    scalarField inflow(nCells, 0);
    for (const labelPair& f : pairs)
    {
        const scalar s = offered(f);
        if (s > 0 && local(f.second())) inflow[f.second()] += s;
        if (s < 0) inflow[f.first()] -= s;
    }
    scalarField accepted(nCells, 1);
    forAll(a, celli)
    {
        if (inflow[celli] > 0)
        {
            accepted[celli] = min(1, (1 - a[celli])*V[celli]/inflow[celli]);
        }
    }
    const scalarField acceptedBoth(withAcross(accepted));

    tmp<surfaceScalarField> tflux
    (
        new surfaceScalarField
        (
            IOobject("residueGatheringFlux", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimVolume/dimTime, Zero)
        )
    );
    surfaceScalarField& phi = tflux.ref();
    const scalar dt = deltaT.value();
    // What leaves this rank's cells, so that the sum over the ranks counts
    // a move across a processor face once.
    scalar moved = 0;
    forAll(pairs, k)
    {
        const labelPair& f = pairs[k];
        const scalar s = offered(f);
        const scalar volume = s*(s > 0 ? acceptedBoth[f.second()] : acceptedBoth[f.first()]);
        const label facei = faces[k];
        if (facei < nInternal)
        {
            phi[facei] = volume/dt;
            moved += mag(volume);
        }
        else
        {
            const label patchi = mesh_.boundaryMesh().whichPatch(facei);
            phi.boundaryFieldRef()[patchi][facei - mesh_.boundaryMesh()[patchi].start()] = volume/dt;
            moved += max(volume, scalar(0));
        }
    }
    moved_.value() += returnReduce(moved, sumOp<scalar>());
    return tflux;
}
