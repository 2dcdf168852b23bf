#include "fixedGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"

template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>>
Foam::flowRegion::toRegion
(
    const GeometricField<Type, fvPatchField, volMesh>& vf
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    const fvMesh& region = subset_->subMesh();
    const labelList& patchMap = subset_->patchMap();

    if (vf.boundaryField()[wallPatch_].fixesValue())
    {
        FatalErrorInFunction
            << "flowRegion: " << vf.name() << " is fixed on patch "
            << mesh_.boundaryMesh()[wallPatch_].name() << " of "
            << mesh_.time().path() << ", the first wall, which takes the"
            << " region's walls (no flux). Give that patch of " << vf.name()
            << " a gradient condition (zeroGradient, fixedFluxPressure) or"
            << " remove flowRegion from fvSolution's PIMPLE" << exit(FatalError);
    }

    wordList patchTypes(region.boundary().size());
    forAll(patchTypes, patchi)
    {
        const label meshPatchi = patchMap[patchi];
        if (region.boundary()[patchi].coupled())
        {
            patchTypes[patchi] = calculatedFvPatchField<Type>::typeName;
        }
        else if (meshPatchi >= 0 && vf.boundaryField()[meshPatchi].fixesValue())
        {
            patchTypes[patchi] = fixedValueFvPatchField<Type>::typeName;
        }
        else
        {
            patchTypes[patchi] = fixedGradientFvPatchField<Type>::typeName;
        }
    }

    tmp<fieldType> tresult
    (
        new fieldType
        (
            IOobject(vf.name(), mesh_.time().timeName(), region, IOobject::NO_READ, IOobject::NO_WRITE, false),
            region,
            vf.dimensions(),
            patchTypes
        )
    );
    fieldType& result = tresult.ref();
    result.primitiveFieldRef() = Field<Type>(vf.primitiveField(), subset_->cellMap());

    forAll(region.boundary(), patchi)
    {
        const label meshPatchi = patchMap[patchi];
        fvPatchField<Type>& regionPatch = result.boundaryFieldRef()[patchi];
        if (regionPatch.coupled())
        {
            continue;
        }
        const bool gradient = isA<fixedGradientFvPatchField<Type>>(regionPatch);
        const Field<Type> meshGradient
        (
            gradient && meshPatchi >= 0
          ? vf.boundaryField()[meshPatchi].snGrad()
          : tmp<Field<Type>>::New()
        );
        forAll(regionPatch, i)
        {
            const label local = meshPatchFace(patchi, i);
            if (gradient)
            {
                refCast<fixedGradientFvPatchField<Type>>(regionPatch).gradient()[i] =
                    local >= 0 ? meshGradient[local] : Zero;
            }
            else if (local >= 0)
            {
                regionPatch[i] = vf.boundaryField()[meshPatchi][local];
            }
        }
    }
    result.correctBoundaryConditions();
    return tresult;
}


template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvsPatchField, Foam::surfaceMesh>>
Foam::flowRegion::toRegion
(
    const GeometricField<Type, fvsPatchField, surfaceMesh>& sf
) const
{
    typedef GeometricField<Type, fvsPatchField, surfaceMesh> fieldType;
    const fvMesh& region = subset_->subMesh();
    const labelList& faceMap = subset_->faceMap();
    const labelList& patchMap = subset_->patchMap();

    tmp<fieldType> tresult
    (
        new fieldType
        (
            IOobject(sf.name(), mesh_.time().timeName(), region, IOobject::NO_READ, IOobject::NO_WRITE, false),
            region,
            dimensioned<Type>(sf.dimensions(), Zero)
        )
    );
    fieldType& result = tresult.ref();
    result.oriented() = sf.oriented();
    forAll(result, facei)
    {
        result[facei] = sf[faceMap[facei]];
    }
    forAll(region.boundary(), patchi)
    {
        fvsPatchField<Type>& regionPatch = result.boundaryFieldRef()[patchi];
        forAll(regionPatch, i)
        {
            const label local = meshPatchFace(patchi, i);
            if (local >= 0)
            {
                regionPatch[i] = sf.boundaryField()[patchMap[patchi]][local];
            }
        }
    }
    return tresult;
}


template<class Type>
void Foam::flowRegion::toMesh
(
    const GeometricField<Type, fvPatchField, volMesh>& regionField,
    GeometricField<Type, fvPatchField, volMesh>& vf
) const
{
    const labelList& cellMap = subset_->cellMap();
    forAll(cellMap, celli)
    {
        vf[cellMap[celli]] = regionField[celli];
    }
}


template<class Type>
void Foam::flowRegion::toMesh
(
    const GeometricField<Type, fvsPatchField, surfaceMesh>& regionField,
    GeometricField<Type, fvsPatchField, surfaceMesh>& sf
) const
{
    const labelList& faceMap = subset_->faceMap();
    const labelList& patchMap = subset_->patchMap();
    forAll(regionField, facei)
    {
        sf[faceMap[facei]] = regionField[facei];
    }
    forAll(regionField.boundaryField(), patchi)
    {
        const fvsPatchField<Type>& regionPatch = regionField.boundaryField()[patchi];
        forAll(regionPatch, i)
        {
            const label local = meshPatchFace(patchi, i);
            if (local >= 0)
            {
                sf.boundaryFieldRef()[patchMap[patchi]][local] = regionPatch[i];
            }
        }
    }
}
