"""workflow/pbf_study/foam_fields.py, the Python reader of OpenFOAM fields,
on fields OpenFOAM itself wrote (run by foam_fields_openfoam_wrote.sh, with
etc/bashrc sourced): a 4 x 3 x 2 mesh of blockMesh, written in ascii at 17
digits by

    setFields        alpha.metal (scalar) and U (vector) nonuniform: 1 and
                     (4 5 6) in a box of cells, 0 and (1 2 3) elsewhere;
                     T (scalar) uniform 300, W (vector) uniform (7 8 9);
    writeCellCentres C (vector) and Cx (scalar), nonuniform;
    writeCellVolumes V (scalar);

then converted to binary by foamFormatConvert and decomposed by decomposePar
into 12 processors (simple, 4 x 3 x 1: processor10 and processor11 too).
Asserts that the reader gives
  - ascii: setFields' values exactly, the cell centres within 1e-15 m of
    the mesh's, the volumes within 1e-12 of dx dy dz, uniform fields their
    value on every cell;
  - binary: the files are binary, and every value equals the ascii one bit
    for bit (17 digits round-trip a double);
  - decomposed: the processors in processor order, their cells one after
    another, each cell (found by its centre) with the serial case's values;
  - errors name the file: a uniform field without its number of cells, a
    list of the wrong length, a file without internalField;
and that read_vector_rows reads a function object's table of vectors.
Seconds on one core."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.environ["PBF_ROOT"], "workflow"))
from pbf_study.foam_fields import (parse_internal_field, processor_directories,  # noqa: E402
                                   read_decomposed_field, read_internal_field, read_vector_rows,
                                   uniform_value)
from pbf_study.staging import StageError  # noqa: E402

NX, NY, NZ = 4, 3, 2
H = 1e-5                                   # the cells are H x H x H
BOX = ((1e-5, 0, 0), (3e-5, 2e-5, 1e-5))   # setFields' box: cells 1-2 in x, 0-1 in y, 0 in z

HEADER = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
FILES = {
    "system/blockMeshDict": HEADER % ("dictionary", "blockMeshDict") + """
vertices ((0 0 0) (4e-5 0 0) (4e-5 3e-5 0) (0 3e-5 0) (0 0 2e-5) (4e-5 0 2e-5) (4e-5 3e-5 2e-5) (0 3e-5 2e-5));
blocks (hex (0 1 2 3 4 5 6 7) (4 3 2) simpleGrading (1 1 1));
boundary ( walls { type wall; faces ((0 4 7 3) (2 6 5 1) (1 5 4 0) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
""",
    "system/controlDict": HEADER % ("dictionary", "controlDict") + """
application none; startFrom latestTime; startTime 0; stopAt endTime; endTime 0; deltaT 1;
writeControl timeStep; writeInterval 1; writeFormat ascii; writePrecision 17; writeCompression off;
timeFormat general; timePrecision 6;
""",
    "system/fvSchemes": HEADER % ("dictionary", "fvSchemes") + """
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; } divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""",
    "system/fvSolution": HEADER % ("dictionary", "fvSolution"),
    "system/setFieldsDict": HEADER % ("dictionary", "setFieldsDict") + """
defaultFieldValues ( volScalarFieldValue alpha.metal 0 volVectorFieldValue U (1 2 3)
    volScalarFieldValue T 300 volVectorFieldValue W (7 8 9) );
regions ( boxToCell { box (%g %g %g) (%g %g %g);
    fieldValues ( volScalarFieldValue alpha.metal 1 volVectorFieldValue U (4 5 6) ); } );
""" % (BOX[0] + BOX[1]),
    "system/decomposeParDict": HEADER % ("dictionary", "decomposeParDict") + """
numberOfSubdomains 12; method simple; coeffs { n (4 3 1); }
""",
}
for name, cls, value in (("alpha.metal", "volScalarField", "0"), ("T", "volScalarField", "0"),
                         ("U", "volVectorField", "(0 0 0)"), ("W", "volVectorField", "(0 0 0)")):
    FILES["0/" + name] = (HEADER % (cls, name) + "dimensions [0 0 0 0 0 0 0];\ninternalField uniform %s;\n"
                          "boundaryField { walls { type zeroGradient; } }\n" % value)


def run(case, *command):
    result = subprocess.run(list(command) + ["-case", case], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError("%s failed:\n%s%s" % (" ".join(command), result.stdout[-2000:], result.stderr[-2000:]))


def centre(i, j, k):
    return ((i + 0.5) * H, (j + 0.5) * H, (k + 0.5) * H)


# blockMesh numbers the cells x fastest, then y, then z.
CENTRES = [centre(i, j, k) for k in range(NZ) for j in range(NY) for i in range(NX)]
IN_BOX = [all(lo <= c <= hi for lo, c, hi in zip(BOX[0], point, BOX[1])) for point in CENTRES]
CELLS = len(CENTRES)


class FoamFieldsOpenFoamWrote(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp()
        cls.ascii, cls.binary = os.path.join(cls.work, "ascii"), os.path.join(cls.work, "binary")
        for name, text in FILES.items():
            os.makedirs(os.path.dirname(os.path.join(cls.ascii, name)), exist_ok=True)
            with open(os.path.join(cls.ascii, name), "w") as file:
                file.write(text)
        run(cls.ascii, "blockMesh")
        run(cls.ascii, "setFields")
        run(cls.ascii, "postProcess", "-func", "writeCellCentres")
        run(cls.ascii, "postProcess", "-func", "writeCellVolumes")
        shutil.copytree(cls.ascii, cls.binary)
        run(cls.binary, "foamDictionary", os.path.join(cls.binary, "system", "controlDict"),
            "-entry", "writeFormat", "-set", "binary")
        run(cls.binary, "foamFormatConvert")
        run(cls.binary, "decomposePar")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work)

    def field(self, case, name, cells=None):
        return read_internal_field(os.path.join(case, "0", name), cells)

    def test_ascii_nonuniform_scalar_and_vector(self):
        self.assertEqual(self.field(self.ascii, "alpha.metal"), [1.0 if b else 0.0 for b in IN_BOX])
        self.assertEqual(self.field(self.ascii, "U"), [(4.0, 5.0, 6.0) if b else (1.0, 2.0, 3.0) for b in IN_BOX])
        self.assertIn(0.0, self.field(self.ascii, "alpha.metal"))
        self.assertIn(1.0, self.field(self.ascii, "alpha.metal"))
        C = self.field(self.ascii, "C", CELLS)
        self.assertEqual(len(C), CELLS)
        for read, point in zip(C, CENTRES):
            self.assertEqual(len(read), 3)
            for a, b in zip(read, point):
                self.assertAlmostEqual(a, b, delta=1e-15)
        self.assertEqual(self.field(self.ascii, "Cx"), [c[0] for c in C])
        for v in self.field(self.ascii, "V"):
            self.assertAlmostEqual(v / H ** 3, 1.0, delta=1e-12)

    def test_ascii_uniform_scalar_and_vector(self):
        with open(os.path.join(self.ascii, "0", "T")) as file:
            self.assertRegex(file.read(), r"\ninternalField +uniform 300;")   # as setFields wrote it
        with open(os.path.join(self.ascii, "0", "W")) as file:
            self.assertRegex(file.read(), r"\ninternalField +uniform \(7 8 9\);")
        self.assertEqual(self.field(self.ascii, "T", CELLS), [300.0] * CELLS)
        self.assertEqual(self.field(self.ascii, "W", CELLS), [(7.0, 8.0, 9.0)] * CELLS)
        self.assertEqual(uniform_value(os.path.join(self.ascii, "0", "T")), 300.0)
        self.assertEqual(uniform_value(os.path.join(self.ascii, "0", "W")), (7.0, 8.0, 9.0))

    def test_binary_equals_ascii_bit_for_bit(self):
        for name in ("alpha.metal", "U", "C", "Cx", "V", "T", "W"):
            with open(os.path.join(self.binary, "0", name), "rb") as file:
                self.assertIn(b"format      binary;", file.read(1000), name)
            self.assertEqual(self.field(self.binary, name, CELLS), self.field(self.ascii, name, CELLS), name)
        # The binary block itself, not a uniform value, for the nonuniform fields.
        with open(os.path.join(self.binary, "0", "C"), "rb") as file:
            self.assertRegex(file.read(), rb"internalField +nonuniform List<vector> *\n24\n\(")

    def test_decomposed_in_processor_order(self):
        processors = processor_directories(self.binary)
        self.assertEqual([os.path.basename(p) for p in processors], ["processor%d" % r for r in range(12)])
        serial = {name: self.field(self.binary, name, CELLS) for name in ("C", "alpha.metal", "U", "V")}
        index = {c: i for i, c in enumerate(serial["C"])}
        C = read_decomposed_field(self.binary, "0", "C")
        self.assertEqual(C, sum((read_internal_field(os.path.join(p, "0", "C")) for p in processors), []))
        self.assertEqual(sorted(index[c] for c in C), list(range(CELLS)))   # every cell once
        # A field uniform in a processor (alpha.metal, U: all their cells
        # inside or outside the box) needs each one's number of cells.
        sizes = [len(read_internal_field(os.path.join(p, "0", "C"))) for p in processors]
        self.assertEqual(sizes, [2] * 12)
        for name in ("alpha.metal", "U", "V"):
            decomposed = read_decomposed_field(self.binary, "0", name, sizes)
            self.assertEqual(decomposed, [serial[name][index[c]] for c in C], name)
        self.assertEqual(read_decomposed_field(self.binary, "0", "T", sizes), [300.0] * CELLS)
        with self.assertRaisesRegex(StageError, "processor0/0/T: internalField is uniform"):
            read_decomposed_field(self.binary, "0", "T")
        with self.assertRaisesRegex(StageError, "12 processor directories, 2 numbers of cells given"):
            read_decomposed_field(self.binary, "0", "T", [12, 12])
        with self.assertRaisesRegex(StageError, "not decomposed"):
            read_decomposed_field(self.ascii, "0", "C")

    def test_errors_name_the_file(self):
        with self.assertRaisesRegex(StageError, "0/T: internalField is uniform .*number of cells"):
            self.field(self.ascii, "T")
        with self.assertRaisesRegex(StageError, "0/alpha.metal: internalField has 24 values, the mesh 25 cells"):
            self.field(self.binary, "alpha.metal", 25)
        with self.assertRaisesRegex(StageError, "controlDict: no internalField"):
            read_internal_field(os.path.join(self.ascii, "system", "controlDict"))
        with self.assertRaisesRegex(StageError, "f: internalField List<vector> 2 holds 5 numbers, not 6"):
            parse_internal_field("nonuniform List<vector> 2((1 2 3) (4 5))", "f")
        with self.assertRaisesRegex(StageError, "f: internalField 'nonuniform List<label>"):
            parse_internal_field("nonuniform List<label> 2(1 2)", "f")

    def test_tensors_as_tuples(self):
        # As the bridge prints them (ascii lists token by token, binary ones compact).
        self.assertEqual(parse_internal_field("nonuniform List<symmTensor> 1 ( ( 1 2 3 4 5 6 ) )"),
                         [(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)])
        self.assertEqual(parse_internal_field("nonuniform List<tensor> 1((1 2 3 4 5 6 7 8 9))"),
                         [tuple(float(v) for v in range(1, 10))])
        self.assertEqual(parse_internal_field("uniform ( 1 0 0 0 1 0 0 0 1 )", cells=2),
                         [(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)] * 2)
        self.assertEqual(parse_internal_field("nonuniform List<scalar> 0()"), [])

    def test_vector_rows_of_a_function_objects_table(self):
        table = os.path.join(self.work, "volFieldValue.dat")
        with open(table, "w") as file:
            file.write("# Volume field value\n# Time        \tvolIntegrate(U)\n"
                       "1e-05\t(1.5 -2e-07 3)\n\n2e-05\t(4 5 6)\t7\n")
        self.assertEqual(read_vector_rows(table), [(1e-05, (1.5, -2e-07, 3.0)), (2e-05, (4.0, 5.0, 6.0))])
        with open(table, "a") as file:
            file.write("3e-05\t(4 5)\n")
        with self.assertRaisesRegex(ValueError, "volFieldValue.dat:6: expected `time \\(x y z\\)"):
            read_vector_rows(table)


if __name__ == "__main__":
    unittest.main(verbosity=2)
