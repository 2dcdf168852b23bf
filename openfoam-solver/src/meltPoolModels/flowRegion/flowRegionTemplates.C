#include "fixedValueFvPatchFields.H"

template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>>
Foam::flowRegion::toRegion
(
    const GeometricField<Type, fvPatchField, volMesh>& vf,
    const word& gradientType
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    const fvMesh& region = subset_->subMesh();
    const labelList& patchMap = subset_->patchMap();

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
            patchTypes[patchi] = gradientType;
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
        if (gradient)
        {
            // The gradient is set: marked updated, so that evaluating does
            // not ask a derived condition for one (fixedFluxPressure's
            // comes from constrainPressure, later).
            regionPatch.fvPatchField<Type>::updateCoeffs();
        }
        forAll(regionPatch, i)
        {
            const label local = meshPatchFace(patchi, i);
            if (gradient)
            {
                refCast<fixedGradientFvPatchField<Type>>(regionPatch).gradient()[i] =
                    local >= 0 ? meshGradient[local] : Zero;
            }
            else
            {
                regionPatch[i] = local >= 0 ? vf.boundaryField()[meshPatchi][local] : Zero;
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
    // Through primitiveFieldRef, which keeps the old time's values first.
    Field<Type>& values = vf.primitiveFieldRef();
    const labelList& cellMap = subset_->cellMap();
    forAll(cellMap, celli)
    {
        values[cellMap[celli]] = regionField[celli];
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
    Field<Type>& values = sf.primitiveFieldRef();
    forAll(regionField, facei)
    {
        values[faceMap[facei]] = regionField[facei];
    }
    auto& boundary = sf.boundaryFieldRef();
    forAll(regionField.boundaryField(), patchi)
    {
        const fvsPatchField<Type>& regionPatch = regionField.boundaryField()[patchi];
        forAll(regionPatch, i)
        {
            const label local = meshPatchFace(patchi, i);
            if (local >= 0)
            {
                boundary[patchMap[patchi]][local] = regionPatch[i];
            }
        }
    }
}
