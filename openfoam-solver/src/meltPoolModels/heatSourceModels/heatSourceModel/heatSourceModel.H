/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::heatSourceModel

Description
    Run-time selectable laser heat source: given the metal fraction and a
    time, the absorbed power density [W/m^3] in every cell. Every model
    deposits exactly the absorbed fraction (absorptionModel) of the beam
    power of the scan path (zero when the beam is off or finds no metal),
    whatever the mesh and the shape of the surface: the power density is a
    model-specific weight normalised by its volume integral. A ray-tracing
    model is another weight.

    constant/heatSourceProperties:

        heatSource      surfaceGaussian;
        absorption      constant;   // absorptionModel
        absorptivity    0.35;       // constant: cite the source in the case
        scanPath        "<constant>/scanPath";
        surfaceGaussianCoeffs { ... }   // optional: else the model's
                                        // entries at the top level

\*---------------------------------------------------------------------------*/

#ifndef heatSourceModel_H
#define heatSourceModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "scanPath.H"
#include "interfaceWeight.H"
#include "absorptionModel.H"

namespace Foam
{

class heatSourceModel
{
protected:

    const fvMesh& mesh_;
    const dictionary dict_;
    const dictionary& coeffs_;
    const autoPtr<absorptionModel> absorption_;
    const scanPath path_;
    mutable scalar absorbedPower_;

    // Unnormalised deposition weight [1/m] of every cell for the beam at
    // `centre` along the model's axis.
    virtual tmp<volScalarField::Internal> weight
    (
        const interfaceWeight& surface,
        const point& centre
    ) const = 0;

public:

    TypeName("heatSourceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        heatSourceModel,
        dictionary,
        (const word& type, const dictionary& dict, const fvMesh& mesh),
        (type, dict, mesh)
    );

    heatSourceModel(const word& type, const dictionary& dict, const fvMesh& mesh);

    // Reads constant/heatSourceProperties; empty if the case has none.
    static autoPtr<heatSourceModel> New(const fvMesh& mesh);

    virtual ~heatSourceModel() = default;

    const scanPath& path() const { return path_; }

    // Beam radius used by the time-step control [m].
    virtual scalar radius() const = 0;

    // Absorbed power density [W/m^3] over the time step from t0 to t1:
    // the beam's mean power over the step, at its mean position, so that
    // the energy deposited is exact even when a step straddles the end of
    // a track.
    tmp<volScalarField::Internal> powerDensity
    (
        const interfaceWeight& surface,
        const scalar t0,
        const scalar t1
    ) const;

    // Mean power that the last powerDensity deposited [W].
    scalar absorbedPower() const { return absorbedPower_; }
};

} // End namespace Foam

#endif
