<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="AdaptiveVolumeRepresentation"
                         class="vtkAdaptiveVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation short_help="Volume rendering by adaptive numerical integration.">
        The Volume representation of image data with its compositing replaced by
        vtkAdaptiveVolumeMapper: each ray is integrated by an adaptive Simpson rule to a
        tolerance (Coupled, Decoupled) or by a fixed-step Riemann sum. The transfer functions,
        the scalar opacity unit distance and the interpolation are the Volume representation's.
        The model interpolates colours linearly in RGB between the colour map's nodes:
        ParaView's default colour maps interpolate in the Diverging space, which it does not
        integrate (set the colour map's Color Space to RGB; the mapper warns otherwise).
        Shading, gradient opacity, 2D transfer functions, cropping, blend modes other than
        composite, multi-component and cell arrays are drawn by the stock ray caster, with a
        warning. Under MPI each rank integrates its brick with the tolerance spread over the
        whole dataset's rays, so the composited image keeps it.
      </Documentation>
      <IntVectorProperty name="IntegrationMethod" label="Integration Method"
                         command="SetIntegrationMethod" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Riemann" />
          <Entry value="1" text="Coupled" />
          <Entry value="2" text="Decoupled" />
        </EnumerationDomain>
        <Documentation>Riemann: a fixed step (Riemann Step). Coupled, Decoupled: adaptive
          Simpson rules of the opacity and colour integrals, with shared or separate steps.
          Changing it recompiles the shader.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ErrorControl" label="Error Control" command="SetErrorControl"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Budget" />
          <Entry value="1" text="Paper" />
        </EnumerationDomain>
        <Documentation>Budget: every ray within Tolerance of the exact integral. Paper: the
          published scheme, for reproduction (it does not keep the tolerance on thin
          features); Step Tuning gives its two settings of the steps.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0.005">
        <Documentation>The largest error of a pixel's colour and opacity, in [0, 1] units.
          A uniform: changing it re-renders without recompiling.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StepTuning" label="Step Tuning" command="SetStepTuning"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Custom" />
          <Entry value="1" text="Paper, CPU" />
          <Entry value="2" text="Paper, GPU" />
        </EnumerationDomain>
        <Documentation>The steps (h0, h_min, h_max): Custom, as set below, or the paper's CPU
          or GPU tuning (Core/avrIntegrator.h), which replace them while
          chosen.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="InitialStep" label="Initial Step (h0)"
                            command="SetInitialStep" number_of_elements="1"
                            default_values="0.5">
        <Documentation>The first step of each ray, in voxels.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="StepTuning" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinStep" label="Min Step (h_min)" command="SetMinStep"
                            number_of_elements="1" default_values="0.1">
        <Documentation>The smallest step, in voxels.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="StepTuning" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxStep" label="Max Step (h_max)" command="SetMaxStep"
                            number_of_elements="1" default_values="3">
        <Documentation>The largest step, in voxels.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="StepTuning" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RiemannStep" label="Riemann Step" command="SetRiemannStep"
                            number_of_elements="1" default_values="0.5">
        <Documentation>The Riemann method's step, in voxels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RiemannPlacement" label="Riemann Placement"
                         command="SetRiemannPlacement" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Midpoint" />
          <Entry value="1" text="Stock" />
        </EnumerationDomain>
        <Documentation>Where the Riemann sum samples: step midpoints, or as the stock
          mapper does.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxStepsPerRay" label="Max Steps Per Ray"
                         command="SetMaxStepsPerRay" number_of_elements="1"
                         default_values="1000000">
        <Documentation>Steps a ray may try before it is cut short.</Documentation>
      </IntVectorProperty>
      <!-- The mapper's own values, read back: a test checks the defaults above against them. -->
      <IntVectorProperty name="IntegrationMethodInfo" command="GetIntegrationMethod"
                         information_only="1" />
      <IntVectorProperty name="ErrorControlInfo" command="GetErrorControl"
                         information_only="1" />
      <DoubleVectorProperty name="ToleranceInfo" command="GetTolerance" information_only="1" />
      <DoubleVectorProperty name="InitialStepInfo" command="GetInitialStep"
                            information_only="1" />
      <DoubleVectorProperty name="MinStepInfo" command="GetMinStep" information_only="1" />
      <DoubleVectorProperty name="MaxStepInfo" command="GetMaxStep" information_only="1" />
      <DoubleVectorProperty name="RiemannStepInfo" command="GetRiemannStep"
                            information_only="1" />
      <IntVectorProperty name="RiemannPlacementInfo" command="GetRiemannPlacement"
                         information_only="1" />
      <IntVectorProperty name="MaxStepsPerRayInfo" command="GetMaxStepsPerRay"
                         information_only="1" />
      <StringVectorProperty name="MapperClassName" command="GetMapperClassName"
                            information_only="1" />
      <StringVectorProperty name="FallbackReason" command="GetFallbackReason"
                            information_only="1" />
      <IntVectorProperty name="ShaderProgramHandle" command="GetShaderProgramHandle"
                         information_only="1" />
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>Adds the Adaptive Volume representation.</Documentation>
      <RepresentationType subproxy="AdaptiveVolumeRepresentation" text="Adaptive Volume" />
      <SubProxy>
        <Proxy name="AdaptiveVolumeRepresentation" proxygroup="representations"
               proxyname="AdaptiveVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <Property name="IntegrationMethodInfo" />
          <Property name="ErrorControlInfo" />
          <Property name="ToleranceInfo" />
          <Property name="InitialStepInfo" />
          <Property name="MinStepInfo" />
          <Property name="MaxStepInfo" />
          <Property name="RiemannStepInfo" />
          <Property name="RiemannPlacementInfo" />
          <Property name="MaxStepsPerRayInfo" />
          <Property name="MapperClassName" />
          <Property name="FallbackReason" />
          <Property name="ShaderProgramHandle" />
          <PropertyGroup label="Adaptive Integration">
            <Property name="IntegrationMethod" />
            <Property name="ErrorControl" />
            <Property name="Tolerance" />
            <Property name="StepTuning" />
            <Property name="InitialStep" />
            <Property name="MinStep" />
            <Property name="MaxStep" />
            <Property name="RiemannStep" />
            <Property name="RiemannPlacement" />
            <Property name="MaxStepsPerRay" />
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
