/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::flowRegion

Description
    The cells where metal or gas can move, on which the solver's flow
    equations (alphaEqnOnRegion.H and flowOnRegion.H: the metal fraction,
    the momentum and the pressure) are solved alone; the temperature is
    solved on the whole mesh. On the default study's layer the
    solid metal is about two thirds of the cells (docs/performance.md, "The
    pressure on the cells that move"): the Carman-Kozeny drag holds it at
    rest, and the mobility of its faces (1/interpolate(A), pEqn.H) is so
    small that its pressure carries almost no flux, but a whole-mesh solve
    still iterates over it.

    The region is every cell that is not metal at rest (a metal fraction
    above 1 - 1e-3 with no liquid), grown by `margin` face layers, as a
    subset of the mesh (fvMeshSubset) whose exposed faces are walls: no
    flux crosses them. Outside it the flux and the velocity are zero, the
    rest the drag makes of the solid in a whole-mesh solve. The region is
    built again before a step whose moving cells reach its outer layer (a
    front moves a cell in about 35 steps on the default layer), and every
    `rebuildInterval` steps, so that it shrinks with a freezing pool.

    The pressure on the region is fixed in one cell of every face-connected
    part (the highest, then the lowest x, then the lowest y: the same cell
    on any decomposition) to its value before the solve: the region's
    walls close every part, so its pressure is known only up to a constant.

    The region is written with each time as the field flowRegion (1 in its
    cells), which ParaView shows, and a restart takes it up.

    Selected in fvSolution's PIMPLE dictionary (without it the flow is
    solved on the whole mesh):
        flowRegion
        {
            margin          3;      // [face layers], default 3
            rebuildInterval 100;    // [steps], default 100
        }
    The exposed faces join the first wall patch of the mesh, whose pressure
    must not be fixed.
\*---------------------------------------------------------------------------*/

#ifndef flowRegion_H
#define flowRegion_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvMeshSubset.H"
#include "uniformDimensionedFields.H"
#include "faceReconstruction.H"
#include "fixedGradientFvPatchFields.H"

namespace Foam
{

class flowRegion
{
    const fvMesh& mesh_;

    // [face layers] of metal at rest around the moving cells.
    const label margin_;

    // [steps] between rebuilds while the moving cells stay inside.
    const label rebuildInterval_;

    // The patch that takes the exposed faces.
    const label wallPatch_;

    autoPtr<fvMeshSubset> subset_;

    // The region's cells less its outer layer: where a moving cell may be
    // without a rebuild.
    boolList inner_;

    // The cells of the region (flags of the mesh's cells).
    boolList inRegion_;

    // The subset's cells whose pressure is fixed, one per part.
    labelList referenceCells_;

    autoPtr<faceReconstruction> reconstruction_;

    // The region's cells (1, else 0) and the time index of its build, kept
    // with each written time: a restarted run continues with the region of
    // the run it continues, whose results it then repeats.
    volScalarField regionCells_;
    uniformDimensionedScalarField builtAtTimeIndex_;

    // The region of the moving cells grown by the margin.
    boolList grown(const boolList& moving) const;

    void build(const boolList& cells);

    // The subset's cells of the highest cell of every part of the region.
    labelList partReferences() const;

    // The face of the mesh's patch of the region's boundary face i of patch
    // regionPatchi, or -1 where the region exposes an internal face or
    // uncouples a coupled one (a wall of the region).
    label meshPatchFace(label regionPatchi, label i) const;

public:

    flowRegion(const fvMesh& mesh, const dictionary& dict);

    // The region of the PIMPLE dictionary's flowRegion entry, or none.
    static autoPtr<flowRegion> New(const fvMesh& mesh, const dictionary& pimpleDict);

    // The cells that can move: any gas or any liquid (flags of the mesh's
    // cells).
    static boolList movingCells
    (
        const volScalarField& alpha1,
        const volScalarField& liquidFraction
    );

    // Build the region again if the moving cells reach its outer layer or
    // rebuildInterval steps have passed.
    void update
    (
        const volScalarField& alpha1,
        const volScalarField& liquidFraction
    );

    // The region's mesh (valid after update).
    const fvMesh& mesh() const { return subset_->subMesh(); }

    // The face reconstruction of the region's mesh.
    const faceReconstruction& reconstruction() const { return reconstruction_(); }

    // The region's cells whose pressure is fixed, one per connected part.
    const labelList& referenceCells() const { return referenceCells_; }

    // A field on the region, with the values of its cells. On the region's
    // boundary it keeps the mesh's conditions in kind: fixed where the
    // mesh's is fixed (its values), elsewhere its face-normal gradient (a
    // zero-gradient condition's is zero, fixedFluxPressure's the one
    // constrainPressure set). On the region's walls (exposed and uncoupled
    // faces) it is what the patch that takes them is: fixed at zero (the
    // velocity of the solid at rest), or of zero gradient (the metal
    // fraction, the pressure: no flux). (fvMeshSubset::interpolate leaves
    // the exposed faces to each condition's mapper, with no mesh face of
    // that patch to map from.)
    // gradientType is the condition where the mesh's is not fixed (a
    // fixedGradient or one derived from it: fixedFluxPressure for p_rgh, so
    // that constrainPressure sets it).
    template<class Type>
    tmp<GeometricField<Type, fvPatchField, volMesh>> toRegion
    (
        const GeometricField<Type, fvPatchField, volMesh>& vf,
        const word& gradientType = fixedGradientFvPatchField<Type>::typeName
    ) const;

    // A face field on the region: the values of its faces, zero on the
    // region's walls.
    template<class Type>
    tmp<GeometricField<Type, fvsPatchField, surfaceMesh>> toRegion
    (
        const GeometricField<Type, fvsPatchField, surfaceMesh>& sf
    ) const;

    // The region's values into the mesh's field, in the region's cells.
    template<class Type>
    void toMesh
    (
        const GeometricField<Type, fvPatchField, volMesh>& regionField,
        GeometricField<Type, fvPatchField, volMesh>& vf
    ) const;

    // The region's values into the mesh's face field, on the region's
    // faces but its walls.
    template<class Type>
    void toMesh
    (
        const GeometricField<Type, fvsPatchField, surfaceMesh>& regionField,
        GeometricField<Type, fvsPatchField, surfaceMesh>& sf
    ) const;

    // The region's pressure into the mesh's: the cells' values, and the
    // gradients of the mesh's fixedFluxPressure patches where the region's
    // (set by its constrainPressure) cover them; then the mesh's boundary
    // values.
    void pressureToMesh(const volScalarField& regionP, volScalarField& p) const;

    // Zero the velocity of the cells outside the region (the solid at
    // rest); the boundary values are the caller's to correct.
    void holdOutside(volVectorField& U) const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "flowRegionTemplates.C"
#endif

#endif
