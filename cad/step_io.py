"""STEP writing through XCAF documents (names, colours, status checked) and STEP reading,
without the OCCT chatter.

Plain file I/O of shapes; :mod:`rollerworm.export.step` wraps the writers with atomic renames.
Plain OCP: nothing here loads cadquery (a cadquery ``Assembly`` handed to the writer is read
by its attributes), so ``build`` and ``check`` do without its ~0.9 s import.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
from pathlib import Path

from OCP.IFSelect import IFSelect_ReturnStatus
from OCP.Interface import Interface_Static
from OCP.STEPCAFControl import STEPCAFControl_Writer
from OCP.STEPControl import STEPControl_Reader, STEPControl_StepModelType
from OCP.TCollection import TCollection_ExtendedString
from OCP.TDataStd import TDataStd_Name
from OCP.TDF import TDF_Label
from OCP.TDocStd import TDocStd_Document
from OCP.TopAbs import TopAbs_SOLID
from OCP.TopLoc import TopLoc_Location
from OCP.XCAFApp import XCAFApp_Application
from OCP.XCAFDoc import XCAFDoc_ColorType, XCAFDoc_DocumentTool
from OCP.XSControl import XSControl_WorkSession

from . import surfaces as sf
from .assembly import Node, part_colour, tree_of

STEP_END = b"END-ISO-10303-21;"  # last statement of every complete STEP file (ISO 10303-21)


def write_part_step(path: str | Path, shape, name: str) -> None:
    """Write one shape to STEP as a single product ``name`` in the colour of its part kind.

    Raises:
        OSError: See :func:`write_step`.
    """
    write_step(path, part_document(shape, name))


def write_assembly_step(path: str | Path, assembly) -> None:
    """Write an assembly to STEP, every instance named (:func:`assembly_document`).

    Args:
        path: Target file.
        assembly: A :class:`~rollerworm.cad.assembly.Node` tree or a cadquery ``Assembly``.

    Raises:
        OSError: See :func:`write_step`.
    """
    write_step(
        path, assembly_document(assembly if isinstance(assembly, Node) else tree_of(assembly))
    )


def part_document(shape, name: str) -> TDocStd_Document:
    """An XCAF document holding one shape as the product ``name`` with its part colour."""
    doc = TDocStd_Document(TCollection_ExtendedString("XmlOcaf"))
    XCAFApp_Application.GetApplication_s().InitDocument(doc)
    label = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main()).AddShape(shape, False)
    TDataStd_Name.Set_s(label, TCollection_ExtendedString(name))
    XCAFDoc_DocumentTool.ColorTool_s(doc.Main()).SetColor(
        label, part_colour(name), XCAFDoc_ColorType.XCAFDoc_ColorSurf
    )
    return doc


def assembly_document(root: Node) -> TDocStd_Document:
    """An XCAF document of an assembly tree, every product and instance named.

    The labels are laid out as cadquery's ``toCAF(assembly, coloredSTEP=True)`` lays them out
    (its STEP files and these are the same text, ``tests/test_step_io.py``): a group is an
    assembly product; a part is a product holding a compound of its shape, coloured by its
    kind, placed by a component named like the part. cadquery names a part's instance but
    not a sub-assembly's, which a STEP reader then shows by its entity number (the wheel
    appeared as ``85``); here every instance takes the name of the product it places.

    Args:
        root: A group node (the top product; its own placement is not written).
    """
    doc = TDocStd_Document(TCollection_ExtendedString("XmlOcaf"))
    XCAFApp_Application.GetApplication_s().InitDocument(doc)
    tool = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    tool.SetAutoNaming_s(False)
    colours = XCAFDoc_DocumentTool.ColorTool_s(doc.Main())

    def named(label, name):
        TDataStd_Name.Set_s(label, TCollection_ExtendedString(name))
        return label

    def placed(node):
        return TopLoc_Location() if node.placement is None else TopLoc_Location(node.placement)

    def group(node: Node) -> TDF_Label:
        label = named(tool.NewShape(), node.name)
        for child in node.children:
            if child.shape is None:
                named(tool.AddComponent(label, group(child), placed(child)), child.name)
                continue
            part = named(tool.NewShape(), child.name)
            tool.SetShape(part, sf.compound([child.shape]))
            colours.SetColor(part, part_colour(child.name), XCAFDoc_ColorType.XCAFDoc_ColorSurf)
            named(tool.AddComponent(label, part, placed(child)), child.name)
        return label

    if root.shape is not None or not root.children:
        raise ValueError(f"assembly root {root.name!r} must be a group of parts")
    group(root)
    tool.UpdateAssemblies()
    return doc


def label_name(label: TDF_Label) -> str:
    """The ``TDataStd_Name`` of an XCAF label, ``""`` if it has none."""
    if not label.IsAttribute(TDataStd_Name.GetID_s()):
        return ""  # FindAttribute would leave a null handle whose Get() crashes
    attr = TDataStd_Name()
    label.FindAttribute(TDataStd_Name.GetID_s(), attr)
    return attr.Get().ToExtString()


def write_step(path: str | Path, doc: TDocStd_Document) -> None:
    """Write an XCAF document to STEP (AP214, mm, names and colours).

    Raises:
        OSError: The writer reported a failure or the file does not end with the STEP
            trailer (OCCT writes through a C++ stream that can stop silently, e.g. on a full
            disk).
    """
    writer = STEPCAFControl_Writer(XSControl_WorkSession(), False)
    writer.SetColorMode(True)
    writer.SetNameMode(True)
    Interface_Static.SetCVal_s("xstep.cascade.unit", "MM")
    Interface_Static.SetCVal_s("write.step.unit", "MM")
    with occt_silenced():
        writer.Transfer(doc, STEPControl_StepModelType.STEPControl_AsIs)
        status = writer.Write(str(path))
    if status != IFSelect_ReturnStatus.IFSelect_RetDone:
        free = shutil.disk_usage(Path(path).resolve().parent).free
        raise OSError(
            errno.EIO,
            f"the STEP writer failed ({status.name}) with "
            f"{free / 1e6:.1f} MB free on its file system",
        )
    if not step_complete(path):
        raise OSError(errno.EIO, "the STEP file is truncated (no END-ISO-10303-21;)")


def step_complete(path: str | Path) -> bool:
    """True if the file ends with the STEP trailer ``END-ISO-10303-21;`` (then blanks only)."""
    with open(path, "rb") as fh:
        size = fh.seek(0, os.SEEK_END)
        fh.seek(max(0, size - 256))
        return fh.read().rstrip().endswith(STEP_END)


@contextlib.contextmanager
def occt_silenced():
    """Detach the OCCT message printers (which write to stdout) for the duration."""
    from OCP.Message import Message

    messenger = Message.DefaultMessenger_s()
    printers = list(messenger.Printers())
    for printer in printers:
        messenger.RemovePrinter(printer)
    try:
        yield
    finally:
        for printer in printers:
            messenger.AddPrinter(printer)


def read_step(path: str | Path):
    """Read a STEP file (in mm; the parser's messages are kept off stdout).

    Returns:
        The file's shapes as one ``TopoDS_Shape`` (a compound when it holds several).

    Raises:
        ValueError: The reader cannot load the file.
    """
    Interface_Static.SetCVal_s("xstep.cascade.unit", "MM")
    reader = STEPControl_Reader()
    with occt_silenced():
        if reader.ReadFile(str(path)) != IFSelect_ReturnStatus.IFSelect_RetDone:
            raise ValueError("STEP File could not be loaded")
        reader.TransferRoots()
    return reader.OneShape()


def step_solids(path: str | Path) -> list:
    """The solids (``TopoDS_Solid``) of a STEP file."""
    return sf.subshapes(read_step(path), TopAbs_SOLID)


def volume_of(solids) -> float:
    """Total volume of several solids, mm^3."""
    return sum(sf.volume(s) for s in solids)
