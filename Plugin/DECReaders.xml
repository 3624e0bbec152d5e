<ServerManagerConfiguration>
  <!--
    Readers of the DEC plugin. A reader proxy lives in the "sources" group; its
    ReaderFactory hint registers the file extension with File > Open (and with
    OpenDataFile in pvpython), which then asks the class's CanReadFile.
  -->
  <ProxyGroup name="sources">

    <!-- ================================================================== -->
    <SourceProxy name="DECOFFReader"
                 class="vtkDECOFFReader"
                 label="DEC OFF Reader">
      <Documentation long_help="Read Geomview OFF polygon meshes (.off): polygons as stored, with optional vertex normals, colours and texture coordinates and face colours."
                     short_help="Read OFF polygon meshes.">
        Reads ASCII Object File Format files (Geomview OFF, the format of the
        CGAL, Princeton and libigl mesh collections). The header keyword may be
        OFF, COFF (vertex colours), NOFF (vertex normals), STOFF (texture
        coordinates), any combination of those prefixes, or nOFF with
        dimension 3; 4OFF (homogeneous), other dimensions and OFF BINARY are
        refused with an error. Comments (#) and blank lines may appear
        anywhere, and the counts may stand on the header line. Every face
        with 3 or more vertices becomes one polygon with the vertex ids of
        the file, not triangulated (use DEC Prepare Mesh or Triangulate before
        the DEC filters); faces with fewer vertices are skipped with a
        warning. Points are double precision. Arrays, when the file has that
        data: point "Normals", point "Colors" (unsigned char RGB or RGBA),
        point "TextureCoordinates", cell "Colors" (the optional face colours;
        faces without one get grey 170), cell "ColorMapIndex" (faces with a
        single colour number, -1 elsewhere), and the field array "OFFHeader"
        holding the header keyword. Any malformed file gives an error naming
        the line and what was expected, and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The OFF file to read (usually ending in .off).
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off"
                       file_description="OFF mesh files (Geomview Object File Format)" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="DECPLYReader"
                 class="vtkDECPLYReader"
                 label="DEC PLY Reader">
      <Documentation long_help="Read PLY meshes (.ply) including triangle strips (tristrips elements), which VTK's own PLY reader ignores."
                     short_help="Read PLY meshes, strips included.">
        Reads Stanford PLY files (ASCII or binary) like ParaView's PLY reader:
        vertices with their colours, normals and texture coordinates, and
        faces as polygons. In addition it reads "tristrips" elements
        (property vertex_indices, -1 starting a new strip), which VTK 9.2's
        reader silently drops, and appends their triangles to the polygons
        with the strip's alternating orientation; the degenerate triangles
        that strips use to turn are dropped. The field array
        "DECNumberOfStripTriangles" counts them. Strip triangles get 0 in the
        faces' cell arrays. An index out of range is an error naming the
        strip. Polygons are not triangulated: use DEC Prepare Mesh before the
        DEC filters when the file has quads or larger faces.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The PLY file to read (usually ending in .ply).
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply"
                       file_description="PLY meshes with triangle strips (DEC)" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
