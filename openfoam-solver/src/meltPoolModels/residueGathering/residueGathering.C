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
    scalarList stepsAcross;
    syncTools::swapBoundaryCellList(mesh_, steps, stepsAcross);

    // How many face neighbours are a step nearer the metal: the cell's
    // shares.
    scalarField nearer(a.size(), 0);
    forAll(neighbour, facei)
    {
        const label o = owner[facei], n = neighbour[facei];
        if (steps[n] < steps[o]) nearer[o] += 1;
        if (steps[o] < steps[n]) nearer[n] += 1;
    }
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                const label celli = pp.faceCells()[i];
                if (stepsAcross[pp.start() + i - nInternal] < steps[celli]) nearer[celli] += 1;
            }
        }
    }

    // The share of its metal a residue cell (two or more steps from the
    // metal, within reach, its metal molten) gives to each nearer
    // neighbour this step.
    scalarField share(a.size(), 0);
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
    scalarList shareAcross;
    syncTools::swapBoundaryCellList(mesh_, share, shareAcross);

    // The share offered from one side of a face to the other (positive:
    // from the first cell to the second).
    const auto offered = [](scalar stepsFrom, scalar shareFrom, scalar stepsTo, scalar shareTo)
    {
        return (shareFrom > 0 && stepsTo < stepsFrom) ? shareFrom
             : (shareTo > 0 && stepsFrom < stepsTo) ? -shareTo : 0;
    };

    // What each cell is offered, and the fraction of it that fits.
    scalarField inflow(a.size(), 0);
    forAll(neighbour, facei)
    {
        const label o = owner[facei], n = neighbour[facei];
        const scalar s = offered(steps[o], share[o], steps[n], share[n]);
        (s > 0 ? inflow[n] : inflow[o]) += mag(s);
    }
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                const label celli = pp.faceCells()[i], bFacei = pp.start() + i - nInternal;
                const scalar s = offered(steps[celli], share[celli], stepsAcross[bFacei], shareAcross[bFacei]);
                if (s < 0) inflow[celli] -= s;
            }
        }
    }
    scalarField accepted(a.size(), 1);
    forAll(a, celli)
    {
        if (inflow[celli] > 0)
        {
            accepted[celli] = min(1, (1 - a[celli])*V[celli]/inflow[celli]);
        }
    }
    scalarList acceptedAcross;
    syncTools::swapBoundaryCellList(mesh_, accepted, acceptedAcross);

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
    scalar moved = 0;
    forAll(neighbour, facei)
    {
        const label o = owner[facei], n = neighbour[facei];
        const scalar s = offered(steps[o], share[o], steps[n], share[n]);
        const scalar volume = s*(s > 0 ? accepted[n] : accepted[o]);
        phi[facei] = volume/dt;
        moved += mag(volume);
    }
    forAll(mesh_.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        if (!pp.coupled())
        {
            continue;
        }
        scalarField& pphi = phi.boundaryFieldRef()[patchi];
        forAll(pp, i)
        {
            const label celli = pp.faceCells()[i], bFacei = pp.start() + i - nInternal;
            const scalar s = offered(steps[celli], share[celli], stepsAcross[bFacei], shareAcross[bFacei]);
            const scalar volume = s*(s > 0 ? acceptedAcross[bFacei] : accepted[celli]);
            pphi[i] = volume/dt;
            // Each side counts what leaves it, so that the sum over the
            // ranks counts a face's move once.
            if (volume > 0) moved += volume;
        }
    }
    moved_.value() += returnReduce(moved, sumOp<scalar>());
    return tflux;
}
