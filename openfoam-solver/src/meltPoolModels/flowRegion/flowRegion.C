#include "flowRegion.H"
#include "cellNeighbours.H"
#include "wallPolyPatch.H"
#include "fixedFluxPressureFvPatchScalarField.H"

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
        << " flowRegion to solve the flow on the whole mesh"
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
    regionCells_
    (
        IOobject
        (
            "flowRegion", mesh.time().timeName(), mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("unbuilt", dimless, -1)
    ),
    builtAtTimeIndex_
    (
        IOobject
        (
            "flowRegionBuilt", mesh.time().timeName(), "uniform", mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        dimensionedScalar("unbuilt", dimless, -1)
    )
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

    if (!subset_.valid() && builtAtTimeIndex_.value() >= 0 && gMin(regionCells_.primitiveField()) >= 0)
    {
        // A restart: the region of the run it continues.
        boolList region(regionCells_.size());
        forAll(region, celli)
        {
            region[celli] = regionCells_[celli] > 0.5;
        }
        const scalar builtAt = builtAtTimeIndex_.value();
        build(region);
        builtAtTimeIndex_.value() = builtAt;
        update(alpha1, liquidFraction);
        return;
    }
    const label sinceBuilt = mesh_.time().timeIndex() - label(builtAtTimeIndex_.value());
    if (outgrown || !subset_.valid() || sinceBuilt >= rebuildInterval_)
    {
        build(grown(moving));
    }
}


Foam::boolList Foam::flowRegion::grown(const boolList& moving) const
{
    boolList region(moving);
    for (label layer = 0; layer < margin_; ++layer)
    {
        const boolList beside(besideSet(mesh_, region));
        forAll(region, celli)
        {
            region[celli] = region[celli] || beside[celli];
        }
    }
    return region;
}


void Foam::flowRegion::build(const boolList& cells)
{
    inRegion_ = cells;
    forAll(inRegion_, celli)
    {
        regionCells_[celli] = inRegion_[celli];
    }
    regionCells_.correctBoundaryConditions();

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

    // The reconstruction's fields live on the old region's mesh: gone first.
    reconstruction_.clear();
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
    reconstruction_.reset(new faceReconstruction(region));
    builtAtTimeIndex_.value() = mesh_.time().timeIndex();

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


void Foam::flowRegion::pressureToMesh(const volScalarField& regionP, volScalarField& p) const
{
    toMesh(regionP, p);
    const labelList& patchMap = subset_->patchMap();
    forAll(p.boundaryField(), patchi)
    {
        if (!isA<fixedFluxPressureFvPatchScalarField>(p.boundaryField()[patchi]))
        {
            continue;
        }
        fixedFluxPressureFvPatchScalarField& meshPatch =
            refCast<fixedFluxPressureFvPatchScalarField>(p.boundaryFieldRef()[patchi]);
        scalarField gradient(meshPatch.gradient());
        forAll(regionP.boundaryField(), regionPatchi)
        {
            const fvPatchScalarField& regionPatch = regionP.boundaryField()[regionPatchi];
            if (patchMap[regionPatchi] != patchi || !isA<fixedGradientFvPatchScalarField>(regionPatch))
            {
                continue;
            }
            const scalarField& regionGradient =
                refCast<const fixedGradientFvPatchScalarField>(regionPatch).gradient();
            forAll(regionPatch, i)
            {
                const label local = meshPatchFace(regionPatchi, i);
                if (local >= 0)
                {
                    gradient[local] = regionGradient[i];
                }
            }
        }
        meshPatch.updateSnGrad(gradient);
    }
    p.correctBoundaryConditions();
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
