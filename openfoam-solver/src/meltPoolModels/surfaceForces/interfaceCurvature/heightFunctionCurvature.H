/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::interfaceCurvatures::heightFunction

Description
    Curvature from height functions on a uniform Cartesian mesh (Cummins,
    Francois and Kothe, Comput. Struct. 83 (2005) 425; Francois et al.,
    J. Comput. Phys. 213 (2006) 141; with the adaptive column length of
    Popinet, J. Comput. Phys. 228 (2009) 5838), in 2-D (one empty
    direction) and 3-D.

    In every interface cell (metal fraction strictly between
    pureTolerance and 1 - pureTolerance), along the direction d of the
    largest component of the normal (Youngs' 3x3(x3) differences of alpha),
    the interface position H is measured in the 3 (2-D) or 3x3 (3-D)
    columns through the cell and its neighbours across d: each column
    extends from the cell's row until it reaches a pure gas cell on the gas
    side and a pure metal cell on the metal side (at most maxColumnCells
    cells each way), and H is the column's base plus the summed metal (or
    gas) fraction times the spacing. Then, with central differences of H
    across d,
        2-D: kappa = s H''/(1 + H'^2)^(3/2)
        3-D: kappa = s [H_xx (1 + H_y^2) + H_yy (1 + H_x^2)
                        - 2 H_xy H_x H_y]/(1 + H_x^2 + H_y^2)^(3/2),
    s = +1 if the metal lies on the +d side, -1 otherwise (positive for
    convex metal). Second-order accurate; it converges under refinement,
    which curvature from -div(n) does not (Cummins et al. 2005).

    Where no direction gives a complete, consistent set of columns (under-
    resolved features: a column without a pure end, or neighbouring
    heights more than two cells apart), the cell takes the mean of its
    neighbours' height-function curvatures (3x3(x3) block), or, with none,
    the smoothedAlpha curvature (alphaSmoothingPasses,
    curvatureSmoothingPasses; defaults 24 and 8). The curvature is then
    extended two cells into the pure cells beside the interface (mean of
    the neighbours that have one), so that every face where the balanced
    face force is non-zero sees the interface's curvature.

    The mesh must be one uniform Cartesian block of cells (any number of
    blockMesh blocks, the same spacing per direction everywhere): checked
    on first use (uniformGrid), a FatalError naming this entry otherwise.
    Its sides may be symmetry planes (mirrored), cyclic (wrapped) or
    anything else (values of the boundary cell held). Decomposed, each
    rank evaluates the interface cells within three cells of its own (the
    reach of the neighbour fill and its two sweeps) from the metal
    fraction within maxColumnCells more (the columns), gathered from the
    ranks that hold them (uniformGrid::gather), so its own cells get the
    curvature they get in serial, whatever the decomposition.

        curvature           heightFunction;
        pureTolerance       1e-3;   // optional
        maxColumnCells      7;      // optional

    The defaults are those with which the quick study's layer 2, melted
    over the rough surface that layer 1 left, kept its melt together
    (issue 12; layer 2's window run alone to 0.9 ms, one rank): with
    1e-6 and 5 the columns failed in 27 % of the interface cells, 9.7 %
    took the smoothed-alpha curvature, and the melt left 29 % of the
    powder volume in the gas as fog; with 1e-6 and 7, 0.2 % and 9 %; with
    1e-3 and 5, 8.8 % and 7 %; with 1e-3 and 7 (or 9), 1.0 % and 2.3 %;
    with 1e-2 and 7, 7 % fog by 0.6 ms. The traces of metal that MULES
    leaves in the gas (1e-6 .. 1e-3) end a column as gas does; the
    smoothing-free columns reach across the two- to three-cell interface
    of a re-melted surface. Layer 1 and the static droplet are unchanged
    (fog 1.01 % against 1.04 %; pressure jump error 8.25e-4 against
    8.21e-4, largest velocity 5.2e-4 against 6.4e-4 m/s).

\*---------------------------------------------------------------------------*/

#ifndef heightFunctionCurvature_H
#define heightFunctionCurvature_H

#include "interfaceCurvature.H"
#include "smoothedAlphaCurvature.H"
#include "uniformGrid.H"
#include "autoPtr.H"

namespace Foam
{
namespace interfaceCurvatures
{

class heightFunction
:
    public interfaceCurvature
{
    const fileName dictName_;
    const scalar pureTolerance_;
    const label maxColumnCells_;
    const smoothedAlpha fallback_;

    // The grid, found on first use (the model is built before the mesh is
    // at hand).
    mutable autoPtr<uniformGrid> grid_;

    // The interface position along d in the column through cell ijk,
    // relative to row r0's cell centre [m]; false if it is incomplete.
    bool columnHeight
    (
        const scalarField& a,
        const FixedList<label, 3>& ijk,
        const label d,
        const label s,
        scalar& H
    ) const;

    bool cellCurvature
    (
        const scalarField& a,
        const FixedList<label, 3>& ijk,
        scalar& kappa
    ) const;

public:

    TypeName("heightFunction");

    explicit heightFunction(const dictionary& dict);

    tmp<volScalarField> curvature
    (
        const volScalarField& alpha,
        const dimensionedScalar& deltaN
    ) const override;
};

} // End namespace interfaceCurvatures
} // End namespace Foam

#endif
