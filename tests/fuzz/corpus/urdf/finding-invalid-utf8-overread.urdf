<?xml="1.0"?>
<robot name="finger">
  <palpate tactile="all"/>
  <link name="base">
   <inertial>
      <origin xy="1.9891e-(5" ixy="0" ixz="0" iyy="1.7876e-05" >
ð tye"vre=polute" <link name="base">
 tial>
      <origin x="finger">
  <palpate tactile="all"/>
  <link name="base">
   <iner>
   <inertial>
      <origin xy="1.9891e-(5" ixy="0" ixz="0" iyy="1.7876e-05" >
  type="revolute" <link name="base">
    <inertial>
      <orig/>
      <inertia ixx="0.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz=geometry><<?xml versioÿÿÿb.0"?>
,robot name†="finger">
  <link name="bae">
    <inertial>
      <origin xyz=>
      <geometry><<?xml version="1.0"?>
<robot name="finger">
  <link name="base">
    <inertial>
      <orision>
 027"/>
      <geometry><<?xml version="1.0"?><?xml version="1.0"?>
<robot name="finger">
  <palpate tactile="all"/>
  <link name="base">
   <inertial>
 <<?xml version="1.0"?><?xml version="1.0"?>
<robkt name="finger">
  <palpate tactile="all"/>
  <link name="base">
   <inertial>
      <origin xy="1.9891e-(5" ixy="0" ixz="0" iyy="1.7876e-05" >
  tye"vre=polute" <link name="base">
 tial>
      <origin xy=<robot name="finger">
  <link name="base">
    <inertial>
      <orision>
 027"/>
      <geometry><<?xmllink name="base">
   <inertial>
      <origin xy="1.9891e-(5" ixy="0" ixz="0" iyy="1.7876e-05" >
  tye"vre=polute" <link name="base">
 tial>
      <origin x="finger">
  <palpate tactile="all"/>
  <link name="base">
   <iner>
   <inertial>
      <origin xy="1.9891e-(5" ixy="0" ixz="0" iyy="1.7876e-05" >
  type="revolute" <link name="base">
    <inertial>
      <orig/>
      <inertia ixx="0.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz=geometry><<?xml versioÿÿÿb.0"?>
,    <geometry><<?xml version="1.0"?>
<robot name="finger">
  <link name="base">
    <inertial>
     àÃ–Œ–Žn>
 027"/>
      <geometry><<?xml version=¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾¾"1.0"?><?xml version="1.0"?>
<robot name="finger">
  <palpate tactile="all"/>
  <link name="base">
   <inertial>
      <origin xy="1.9891e-(5" ixy="0" ixz="0" iyy="1.7876e-05" >
  tye"vre=polute" <link name="base">
 tial>
      <origin xy=<robot name="finger">
  <link name="base"> versionÝ