import sys; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from decomp import *
d=get(sys.argv[1]); P,O=params(sys.argv[2]); t=d['t']; dt=t[1]-t[0]
lopt=0.035
def sf_terms(leg):
    c=contra[leg]; l=d[leg+'_SF_l_ce_norm']; lstand=l[0]
    v=np.r_[0,np.diff(l)/dt]
    T={}
    T['S0']=np.full(len(l),P['S0_SF'])
    T['own_load_x_stretch']=P['G_SF_F']*d[leg+'_grf']/BW*P['G_SF_L']*((l-lstand)*lopt-P['l_off_SF'])
    T['F_A']=P['G_SF_FA']*d[c+'_grf']/BW
    T['post_L']=P['G_stance_Lp']*(l-1-P['lambda_stance_SF']); T['post_V']=P['G_stance_Vp']*v
    for k in T: T[k]=np.r_[T[k][0],T[k][:-1]]
    T['pred']=np.clip(sum(T.values()),0.01,1); return T
keys=['S0','own_load_x_stretch','F_A','post_L','post_V']
for leg in ['LF','RF']:
    T=sf_terms(leg); st=(d[leg+'_swing_law']<0.5)&(t>=2)
    err=np.abs(T['pred'][st]-d[leg+'_SF_stim'][st]); print(leg,'SF replica |err| mean %.4f max %.4f'%(err.mean(),err.max()))
    print('  all stance: stim %.2f'%d[leg+'_SF_stim'][st].mean(),' '.join('%s %.2f'%(k,T[k][st].mean()) for k in keys),' | SE stim %.3f (at floor %.2f)'%(d[leg+'_SE_stim'][st].mean(),np.mean(d[leg+'_SE_stim'][st]<=0.0101)))
    for name,(a,b) in [('A',(0,0.3)),('B',(0.3,0.59))]:
        idx=[]
        for i,j,s in liftoffs(d,leg):
            ph,_=rg_phase(d,leg,i)
            if s and a<=ph<b and d[leg+'_swing_law'][i]<0.5: idx+=list(range(i-30,i))
        idx=np.array(idx)
        print('  30 ms before cluster %s (%d ms): stim %.2f own grf %.1f N contra grf %.1f N shoulder torque %.2f;'%(name,len(idx),d[leg+'_SF_stim'][idx].mean(),d[leg+'_grf'][idx].mean(),d[contra[leg]+'_grf'][idx].mean(),d[leg+'_shoulder_torque'][idx].mean()),' '.join('%s %.2f'%(k,T[k][idx].mean()) for k in keys))
