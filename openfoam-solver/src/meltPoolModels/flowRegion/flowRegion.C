#include "flowRegion.H"
#include "cellNeighbours.H"
#include "fvm.H"
#include "fvc.H"
#include "wallPolyPatch.H"

namespace
{

// A metal fraction above this, with no liquid, is metal at rest.
constexpr Foam::scalar restingMetal = 1 - 1e-3;

// Orders cells by height, highest first, then by x and y, lowest first.
bool before(const Foam::vector& a, const Foam::vector& b)
{
    if (a.z() != b.z()) return a.z() > b.z();
    if (a.x() != b.x()) return a.x() < b.x();
    return a.y() < b.y();
}

Foam::label firstWallPatch(const Foam::fvMesh& mesh)
{
    for (const Foam::polyPatch& pp : mesh.boundaryMesh())
    {
        if (Foam::isA<Foam::wallPolyPatch>(pp))
        {
            return pp.index();
        }
    }
    FatalErrorInFunction
        << "flowRegion (fvSolution PIMPLE): the mesh of " << mesh.time().path()
        << " has no wall patch to take the region's exposed faces. Give the"
        << " mesh a wall (the studies' blockMeshDict has four), or remove"
        << " flowRegion to solve the pressure on the whole mesh"
        << Foam::exit(Foam::FatalError);
    return -1;
}

} // End anonymous namespace


Foam::flowRegion::flowRegion(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    margin_(dict.lookupOrDefault<label>("margin", 3)),
    rebuildInterval_(dict.lookupOrDefault<label>("rebuildInterval", 100)),
    wallPatch_(firstWallPatch(mesh)),
    inner_(mesh.nCells(), false),
    inRegion_(mesh.nCells(), false),
    builtAtTimeIndex_(-1)
{
    if (margin_ < 1 || rebuildInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "flowRegion: margin " << margin_ << " and rebuildInterval "
            << rebuildInterval_ << " must both be at least 1 (face layers of"
            << " solid around the moving cells; steps between rebuilds)"
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::flowRegion> Foam::flowRegion::New
(
    const fvMesh& mesh,
    const dictionary& pimpleDict
)
{
    if (!pimpleDict.isDict("flowRegion"))
    {
        return autoPtr<flowRegion>();
    }
    return autoPtr<flowRegion>(new flowRegion(mesh, pimpleDict.subDict("flowRegion")));
}


Foam::boolList Foam::flowRegion::movingCells
(
    const volScalarField& alpha1,
    const volScalarField& liquidFraction
)
{
    boolList moving(alpha1.size());
    forAll(moving, celli)
    {
        moving[celli] = alpha1[celli] < restingMetal || liquidFraction[celli] > 0;
    }
    return moving;
}


void Foam::flowRegion::update
(
    const volScalarField& alpha1,
    const volScalarField& liquidFraction
)
{
    const boolList moving(movingCells(alpha1, liquidFraction));

    bool outgrown = false;
    forAll(moving, celli)
    {
        if (moving[celli] && !inner_[celli])
        {
            outgrown = true;
            break;
        }
    }
    reduce(outgrown, orOp<bool>());

    const label sinceBuilt = mesh_.time().timeIndex() - builtAtTimeIndex_;
    if (outgrown || !subset_.valid() || sinceBuilt >= rebuildInterval_)
    {
        build(moving);
    }
}


void Foam::flowRegion::build(const boolList& moving)
{
    inRegion_ = moving;
    for (label layer = 0; layer < margin_; ++layer)
    {
        const boolList beside(besideSet(mesh_, inRegion_));
        forAll(inRegion_, celli)
        {
            inRegion_[celli] = inRegion_[celli] || beside[celli];
        }
    }

    boolList outside(inRegion_.size());
    forAll(outside, celli)
    {
        outside[celli] = !inRegion_[celli];
    }
    const boolList besideOutside(besideSet(mesh_, outside));
    forAll(inner_, celli)
    {
        inner_[celli] = inRegion_[celli] && !besideOutside[celli];
    }

    subset_.reset(new fvMeshSubset(mesh_));
    subset_->setCellSubset(bitSet(inRegion_), wallPatch_, true);

    // The subset's mesh reads the case's schemes (it is registered under
    // the mesh's own name, so they are system/fvSchemes).
    fvMesh& region = subset_->subMesh();
    region.fvSchemes::readOpt() = IOobject::MUST_READ;
    region.fvSchemes::read();
    region.fvSolution::readOpt() = IOobject::MUST_READ;
    region.fvSolution::read();

    referenceCells_ = partReferences();
    builtAtTimeIndex_ = mesh_.time().timeIndex();

    const label nRegion = returnReduce(subset_->cellMap().size(), sumOp<label>());
    const label nMesh = returnReduce(mesh_.nCells(), sumOp<label>());
    Info<< "Flow region at t = " << mesh_.time().timeName() << ": " << nRegion
        << " cells of " << nMesh << " (" << 100.0*nRegion/nMesh << " %), "
        << returnReduce(referenceCells_.size(), sumOp<label>()) << " part(s)"
        << endl;
}


Foam::labelList Foam::flowRegion::partReferences() const
{
    label nParts = 0;
    const labelList part(connectedParts(mesh_, inRegion_, nParts));
    const vectorField& centres = mesh_.cellCentres();

    const vector none(GREAT, GREAT, -GREAT);
    List<vector> highest(nParts, none);
    forAll(part, celli)
    {
        if (part[celli] >= 0 && before(centres[celli], highest[part[celli]]))
        {
            highest[part[celli]] = centres[celli];
        }
    }
    Pstream::listCombineGather
    (
        highest,
        [](vector& a, const vector& b) { if (before(b, a)) a = b; }
    );
    Pstream::listCombineScatter(highest);

    labelList baseToRegion(mesh_.nCells(), -1);
    const labelList& cellMap = subset_->cellMap();
    forAll(cellMap, regionCelli)
    {
        baseToRegion[cellMap[regionCelli]] = regionCelli;
    }

    DynamicList<label> references(nParts);
    forAll(part, celli)
    {
        if (part[celli] >= 0 && centres[celli] == highest[part[celli]])
        {
            references.append(baseToRegion[celli]);
        }
    }
    return labelList(std::move(references));
}


Foam::label Foam::flowRegion::meshPatchFace(const label regionPatchi, const label i) const
{
    const label meshPatchi = subset_->patchMap()[regionPatchi];
    if (meshPatchi < 0)
    {
        return -1;
    }
    const polyPatch& meshPatch = mesh_.boundaryMesh()[meshPatchi];
    const label local =
        subset_->faceMap()[subset_->subMesh().boundary()[regionPatchi].start() + i]
      - meshPatch.start();
    return (local >= 0 && local < meshPatch.size()) ? local : -1;
}


Foam::tmp<Foam::surfaceScalarField> Foam::flowRegion::solvePressure
(
    volScalarField& p,
    const surfaceScalarField& mobility,
    const surfaceScalarField& phiHbyA,
    const dictionary& solverControls
) const
{
    if (p.boundaryField()[wallPatch_].fixesValue())
    {
        FatalErrorInFunction
            << "flowRegion: " << p.name() << " is fixed on patch "
            << mesh_.boundaryMesh()[wallPatch_].name() << " of "
            << mesh_.time().path() << ", the first wall, which takes the"
            << " region's walls (no flux). Give that patch of " << p.name()
            << " a flux condition (fixedFluxPressure) or remove flowRegion"
            << " from fvSolution's PIMPLE" << exit(FatalError);
    }
    volScalarField regionP(toRegion(p));
    const surfaceScalarField regionMobility(toRegion(mobility));
    const surfaceScalarField regionPhiHbyA(toRegion(phiHbyA));

    subset_->subMesh().setFluxRequired(regionP.name());
    fvScalarMatrix pEqn
    (
        fvm::laplacian(regionMobility, regionP) == fvc::div(regionPhiHbyA)
    );
    for (const label celli : referenceCells_)
    {
        pEqn.setReference(celli, regionP[celli], true);
    }
    pEqn.solve(solverControls);

    toMesh(regionP, p);
    p.correctBoundaryConditions();

    // phiHbyA's own values outside the region: phiHbyA minus them is zero.
    tmp<surfaceScalarField> tflux
    (
        new surfaceScalarField(IOobject("pressureFlux", mesh_.time().timeName(), mesh_), phiHbyA)
    );
    toMesh(pEqn.flux()(), tflux.ref());
    return tflux;
}


void Foam::flowRegion::holdOutside(volVectorField& U) const
{
    vectorField& velocity = U.primitiveFieldRef();
    forAll(inRegion_, celli)
    {
        if (!inRegion_[celli])
        {
            velocity[celli] = Zero;
        }
    }
}
